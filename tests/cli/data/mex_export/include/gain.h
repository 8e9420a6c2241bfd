//
// File: gain.h
//
// GPU Coder version                    : 2.2
//
#pragma once
// Include Files
#include "rtwtypes.h"
#include "emlrt.h"
#include "mex.h"

// Function Declarations
void gain(const emlrtStack *sp, const real32_T x[64], real32_T y[64]);
