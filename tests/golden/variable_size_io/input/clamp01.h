//
// File: clamp01.h
//
// GPU Coder version                    : 2.3
//
#ifndef CLAMP01_H
#define CLAMP01_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void clamp01(real_T *v);

#endif
