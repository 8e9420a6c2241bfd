//
// File: reduce_codegen.h
//
// GPU Coder version                    : 2.4
//
#ifndef REDUCE_CODEGEN_H
#define REDUCE_CODEGEN_H

// Include Files
#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

// Function Declarations
namespace coder
{
  namespace gpucoder
  {
    namespace internal
    {
      __device__ real_T clampFunc_device(real_T input1, real_T lo, real_T hi);
      __device__ real_T maxFunc_device(real_T input1, real_T input2);
    }
  }
}

#endif

//
// File trailer for reduce_codegen.h
//
// [EOF]
//
