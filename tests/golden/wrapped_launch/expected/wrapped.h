//
// File: wrapped.h
//
#ifndef WRAPPED_H
#define WRAPPED_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void wrapped(const real_T x[1000], real_T scale, real_T z[1000]);

#endif
