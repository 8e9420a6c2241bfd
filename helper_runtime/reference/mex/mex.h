// mex.h stand-in for `gc2cl verify` only (see emlrt.h): messages print; an error exits (76).
#ifndef GC2CL_VERIFY_MEX_H
#define GC2CL_VERIFY_MEX_H
#include <cstdio>
#include <cstdlib>
#include "emlrt.h"
#include "matrix.h"
template <class... A>
[[noreturn]] void mexErrMsgIdAndTxt(const char* id, const char* text, A&&...) {
  std::fprintf(stderr, "MEX error (verify stand-in) %s: %s\n", id ? id : "", text ? text : "");
  std::exit(76);
}
template <class... A>
void mexWarnMsgIdAndTxt(const char* id, const char* text, A&&...) {
  std::fprintf(stderr, "MEX warning (verify stand-in) %s: %s\n", id ? id : "", text ? text : "");
}
template <class... A>
int mexPrintf(const char* text, A&&...) { return std::fputs(text ? text : "", stdout); }
#endif  // GC2CL_VERIFY_MEX_H
