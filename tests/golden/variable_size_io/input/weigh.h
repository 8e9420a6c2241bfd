//
// File: weigh.h
//
// GPU Coder version                    : 2.3
//
#ifndef WEIGH_H
#define WEIGH_H

// Include Files
#include <stddef.h>
#include "rtwtypes.h"
#include "weigh_types.h"

// Function Declarations
extern void weigh(const real_T w_data[], const int32_T w_size[2], const
                  emxArray_real_T *x, emxArray_real_T *y);

#endif
