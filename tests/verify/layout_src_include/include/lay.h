//
// File: lay.h
//
// A verify test case in GPU Coder's style, not its output: an export whose sources sit in src/
// and headers in include/, with two entry points (lay, lay_scale).
//
#ifndef LAY_H
#define LAY_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void lay(const real_T x[64], real_T y[64]);

#endif
