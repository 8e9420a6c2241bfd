//
// File: sortidx.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 25-Dec-2026 10:00:00
//
#ifndef SORTIDX_H
#define SORTIDX_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void sortidx(const real_T x[48], const int32_T k[48], real_T y[48],
                    real_T yidx[48], int32_T ks[48], real_T kidx[48]);

#endif
//
// File trailer for sortidx.h
//
// [EOF]
//
