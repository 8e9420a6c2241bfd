//
// File: spectrum.h
//
// GPU Coder version                    : 2.0
//
#ifndef SPECTRUM_H
#define SPECTRUM_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void spectrum(const creal_T x[64], creal_T y[64], creal_T z[32]);

#endif
