//
// File: nested.h
//
// GPU Coder version                    : 2.2
//
#ifndef NESTED_H
#define NESTED_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void nested(const real_T x[37], boolean_T b[37], int32_T c[37]);

#endif
