//
// File: colscale.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 25-Dec-2026 10:00:00
//
#ifndef COLSCALE_H
#define COLSCALE_H

// Include Files
#include "rtwtypes.h"
#include "coder_array.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void colscale(const coder::array<real_T, 2U> &x, real_T g,
                     coder::array<real_T, 2U> &y, coder::array<real_T, 1U> &s);

#endif
//
// File trailer for colscale.h
//
// [EOF]
//
