//
// File: lusolve.h
//
// GPU Coder version                    : 24.1
//
#ifndef LUSOLVE_H
#define LUSOLVE_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern int32_T lusolve(const real_T A[25], const real_T B[5], real_T x[5]);

#endif
