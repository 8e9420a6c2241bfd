//
// File: gemm.h
//
// GPU Coder version                    : 24.1
//
#ifndef GEMM_H
#define GEMM_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void gemm(const real_T a[15], const real_T b[10], const real32_T m[15],
                 const real32_T x[5], real_T c[6], real32_T y[3]);

#endif
