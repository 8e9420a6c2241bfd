//
// File: gate.h
//
// A verify test case, not GPU Coder output: see gate.cu.
//
#ifndef GATE_H
#define GATE_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void gate(const real_T x[64], real_T y[64]);

#endif
