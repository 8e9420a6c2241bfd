//
// File: lay_scale.h
//
#ifndef LAY_SCALE_H
#define LAY_SCALE_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void lay_scale(const real32_T a[32], real32_T s, real32_T b[32]);

#endif
