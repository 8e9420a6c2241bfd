//
// File: atomics.h
//
// GPU Coder version                    : 2.4
//
#ifndef ATOMICS_H
#define ATOMICS_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void atomics(const int32_T x[], int32_T n, uint32_T hist[16], uint32_T counters[2],
                    unsigned long long int wide[3], long long int swide[1], real32_T f[],
                    real32_T fold[]);

#endif

//
// File trailer for atomics.h
//
// [EOF]
//
