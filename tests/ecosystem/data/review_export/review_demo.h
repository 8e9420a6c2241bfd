//
// File: review_demo.h
//
// GPU Coder version                    : 24.1
//

#ifndef REVIEW_DEMO_H
#define REVIEW_DEMO_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void review_demo(const real_T x[4096], real_T y[4096], real_T *total);

#endif
