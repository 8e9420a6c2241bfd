//
// File: reduce_codegen.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "reduce_codegen.h"

// Function Definitions
//
// Arguments    : real_T input1
//                real_T input2
// Return Type  : real_T
//
namespace coder
{
  namespace gpucoder
  {
    namespace internal
    {
      __device__ real_T maxFunc_device(real_T input1, real_T input2)
      {
        real_T red;
        if (input1 > input2) {
          red = input1;
        } else {
          red = input2;
        }

        return red;
      }

      //
      // Arguments    : real_T input1
      //                real_T lo
      //                real_T hi
      // Return Type  : real_T
      //
      __device__ real_T clampFunc_device(real_T input1, real_T lo, real_T hi)
      {
        return -maxFunc_device(-maxFunc_device(input1, lo), -hi);
      }
    }
  }
}

//
// File trailer for reduce_codegen.cu
//
// [EOF]
//
