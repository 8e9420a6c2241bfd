//
// File: closure.h
//
// GPU Coder version                    : 21.1
//
#ifndef CLOSURE_H
#define CLOSURE_H

// Include Files
#include "rtwtypes.h"
#include "chart_types.h"

// Function Declarations
extern void closure(real_T scale, real32_T responses[32], const chart_Bus_Pose
                    *pose, real_T angles[7]);

#endif
