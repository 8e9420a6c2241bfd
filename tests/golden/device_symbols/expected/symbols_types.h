//
// File: symbols_types.h
//
// GPU Coder version                    : 2.4
//
#ifndef SYMBOLS_TYPES_H
#define SYMBOLS_TYPES_H

// Include Files
#include "rtwtypes.h"

// Type Definitions
struct stats_T {
  real_T scale;
  int32_T hits;
  real32_T peak[4];
};

#endif

//
// File trailer for symbols_types.h
//
// [EOF]
//
