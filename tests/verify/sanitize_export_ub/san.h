//
// File: san.h
//
// A verify test case, not GPU Coder output: see san.cu.
//
#ifndef SAN_H
#define SAN_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void san(const real_T x[16], real_T y[16]);

#endif
