//
// File: clamp01.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "opencl_helper.h"
#include "clamp01.h"

// Function Definitions
void clamp01(real_T *v)
{
  if (*v < 0.0) {
    *v = 0.0;
  }

  if (*v > 1.0) {
    *v = 1.0;
  }
}
