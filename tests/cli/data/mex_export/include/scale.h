//
// File: scale.h
//
// GPU Coder version                    : 2.2
//
#pragma once
// Include Files
#include "rtwtypes.h"

// Function Declarations
void scale(const int32_T x[64], int32_T y[64]);
