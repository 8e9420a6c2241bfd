// matrix.h stand-in for `gc2cl verify` only (see emlrt.h): the non-finite constants MEX code reads.
#ifndef GC2CL_VERIFY_MATRIX_H
#define GC2CL_VERIFY_MATRIX_H
#include <cmath>
#include <limits>
struct mxArray_tag;
typedef struct mxArray_tag mxArray;
inline double mxGetNaN() { return std::numeric_limits<double>::quiet_NaN(); }
inline double mxGetInf() { return std::numeric_limits<double>::infinity(); }
inline double mxGetEps() { return std::numeric_limits<double>::epsilon(); }
inline bool mxIsNaN(double x) { return std::isnan(x); }
inline bool mxIsInf(double x) { return std::isinf(x); }
inline bool mxIsFinite(double x) { return std::isfinite(x); }
#endif  // GC2CL_VERIFY_MATRIX_H
