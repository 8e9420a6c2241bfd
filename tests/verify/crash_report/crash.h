//
// File: crash.h
//
// A verify test case, not GPU Coder output: see crash.cu.
//
#ifndef CRASH_H
#define CRASH_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void crash(const real_T x[16], real_T y[16]);

#endif
