// The MEX stand-in (reference/mex/emlrt.h) builds code shaped like GPU Coder's MATLAB callbacks
// (feval through emlrtCallMATLABR2012b, mxArray marshalling) and stops a run that reaches one with
// exit 76, which verify reports as "not compared". Without an argument the program only runs the
// parts that need no MATLAB and exits 0; with "feval" it reaches a callback.
#include <cstdio>
#include <cstring>

#include "emlrt.h"

namespace {
emlrtCTX emlrtRootTLSGlobal = nullptr;
emlrtMCInfo feval_site = {1, 2, "feval", ""};

// As GPU Coder emits them: a MATLAB function called by name, and a scalar marshalled back.
const mxArray* feval(const mxArray* m1, const mxArray* m2, emlrtMCInfo* location) {
  const mxArray* pArrays[2] = {m1, m2};
  const mxArray* m;
  return emlrtCallMATLABR2012b(emlrtRootTLSGlobal, 1, &m, 2, &pArrays[0], "feval", true, location);
}
double marshall_scalar(const mxArray* src, const emlrtMsgIdentifier* msgId) {
  static const int dims = 0;
  emlrtCheckBuiltInR2012b(emlrtRootTLSGlobal, msgId, src, "double", false, 0U, (void*)&dims);
  const double ret = *static_cast<double*>(emlrtMxGetData(src));
  emlrtDestroyArray(&src);
  return ret;
}
}  // namespace

int main(int argc, char** argv) {
  emlrtInitGPU(emlrtRootTLSGlobal);
  if (argc > 1 && std::strcmp(argv[1], "feval") == 0) {
    emlrtMsgIdentifier id = {"y", nullptr, false};
    const double y = marshall_scalar(feval(emlrtCreateDoubleScalar(1.0), nullptr, &feval_site), &id);
    std::printf("returned %g: the callback did not stop the run\n", y);
    return 1;
  }
  std::printf("no MATLAB callback reached\n");
  return 0;
}
