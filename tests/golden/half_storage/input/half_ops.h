//
// File: half_ops.h
//
// GPU Coder version                    : 2.4
//
#ifndef HALF_OPS_H
#define HALF_OPS_H

// Include Files
#include "rtwtypes.h"
#include "cuda_fp16.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void half_ops(const real32_T a[], const real_T b[], int32_T n, __half a_h[],
                     __half b_h[], __half sq[], __half sum[], __half quot[]);

#endif

//
// File trailer for half_ops.h
//
// [EOF]
//
