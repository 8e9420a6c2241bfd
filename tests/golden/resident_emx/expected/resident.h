//
// File: resident.h
//
// GPU Coder version                    : 1.4
//
#ifndef RESIDENT_H
#define RESIDENT_H

// Include Files
#include <stddef.h>
#include "rtwtypes.h"
#include "resident_types.h"

// Function Declarations
extern void resident(const emxArray_real_T *x, real_T scale, emxArray_real_T *y);

#endif
