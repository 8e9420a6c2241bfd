//
// File: reduce.h
//
// GPU Coder version                    : 2.3
//
#ifndef REDUCE_H
#define REDUCE_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
extern void reduce(const real_T x_data[], const int32_T x_size[1], const int32_T
                   y_data[], uint32_T block, real_T partial[4097], int32_T *total,
                   uint32_T *largest);

#endif

//
// File trailer for reduce.h
//
// [EOF]
//
