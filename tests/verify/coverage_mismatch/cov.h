//
// File: cov.h
//
// A verify test case, not GPU Coder output: see cov.cu.
//
#ifndef COV_H
#define COV_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void cov(const real_T x[32], real_T y[32]);

#endif
