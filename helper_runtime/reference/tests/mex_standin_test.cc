// The MEX stand-in (reference/mex/emlrt.h) builds code shaped like GPU Coder's MATLAB callbacks
// (feval through emlrtCallMATLABR2012b, mxArray marshalling) and stops a run that reaches one with
// exit 76, which verify reports as "not compared". Without an argument the program only runs the
// parts that need no MATLAB (the first-time flag, tic/toc's clock) and exits 0; with "feval" it
// reaches a callback.
#include <cstdio>
#include <cstdlib>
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
bool once_ran = false;
void project_once() { once_ran = true; }
// As GPU Coder's PROJECT_initialize is shaped: the one-time set-up behind emlrtFirstTimeR2012b.
void project_initialize() {
  if (emlrtFirstTimeR2012b(emlrtRootTLSGlobal)) project_once();
}
// tic/toc as MATLAB Coder generates them for MEX targets.
emlrtTimespec tic() {
  emlrtTimespec tstart;
  if (emlrtClockGettimeMonotonic(&tstart) != 0) std::exit(2);
  return tstart;
}
double toc(double tstart_tv_sec, double tstart_tv_nsec) {
  emlrtTimespec tnow;
  if (emlrtClockGettimeMonotonic(&tnow) != 0) std::exit(2);
  return (tnow.tv_sec - tstart_tv_sec) + (tnow.tv_nsec - tstart_tv_nsec) / 1.0E+9;
}
}  // namespace

int main(int argc, char** argv) {
  emlrtInitGPU(emlrtRootTLSGlobal);
  project_initialize();
  if (!once_ran) return 3;  // the first call must say "first time"
  once_ran = false;
  project_initialize();
  if (once_ran) return 4;   // and later calls must not
  const emlrtTimespec t0 = tic();
  const double elapsed = toc(t0.tv_sec, t0.tv_nsec);
  if (!(elapsed >= 0.0 && elapsed < 60.0)) return 5;
  if (argc > 1 && std::strcmp(argv[1], "feval") == 0) {
    emlrtMsgIdentifier id = {"y", nullptr, false};
    const double y = marshall_scalar(feval(emlrtCreateDoubleScalar(1.0), nullptr, &feval_site), &id);
    std::printf("returned %g: the callback did not stop the run\n", y);
    return 1;
  }
  std::printf("no MATLAB callback reached\n");
  return 0;
}
