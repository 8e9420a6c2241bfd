//
// File: ns.h
//
// GPU Coder version                    : 2.2
//
#ifndef NS_H
#define NS_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void ns(const real_T x[45], real_T g, real_T y[45]);

#endif
