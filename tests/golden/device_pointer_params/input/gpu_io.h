//
// File: gpu_io.h
//
// GPU Coder version                    : 2.3
//
#ifndef GPU_IO_H
#define GPU_IO_H

// Include Files
#include <stddef.h>
#include "rtwtypes.h"

// Function Declarations
extern void gpu_io(const real_T x[256], real_T y[256]);

#endif
