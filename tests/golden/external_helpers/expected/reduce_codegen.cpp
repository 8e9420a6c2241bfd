//
// File: reduce_codegen.cu
//
// GPU Coder version                    : 2.4
//

// Include Files
#include "opencl_helper.h"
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
      /* gc2cl: maxFunc_device moved to reduce_codegen.cl */

/* gc2cl: clampFunc_device moved to reduce_codegen.cl */
    }
  }
}

//
// File trailer for reduce_codegen.cu
//
// [EOF]
//
