//
// File: cumsums.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 25-Dec-2026 10:00:00
//
#ifndef CUMSUMS_H
#define CUMSUMS_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void cumsums(const real_T x[48], const int32_T k[48], real_T c1[48],
                    real_T c2[48], real_T c3[48], int32_T ck[48]);

#endif
//
// File trailer for cumsums.h
//
// [EOF]
//
