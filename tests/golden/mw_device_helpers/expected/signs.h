//
// File: signs.h
//
// GPU Coder version                    : 2.1
//
#ifndef SIGNS_H
#define SIGNS_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void signs(const real_T x[33], const real32_T f[33], real_T sx[33],
                  real32_T sf[33]);

#endif
