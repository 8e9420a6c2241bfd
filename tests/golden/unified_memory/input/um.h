//
// File: um.h
//
// GPU Coder version                    : 2.1
//
#ifndef UM_H
#define UM_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void um(const real_T x[300], real_T y[300]);

#endif
