//
// File: scale.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : (example for gc2cl)
//

#ifndef SCALE_H
#define SCALE_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void scale(const real_T x[1024], real_T k, real_T y[1024]);

#endif
//
// File trailer for scale.h
//
// [EOF]
//
