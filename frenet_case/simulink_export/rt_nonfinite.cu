//
// File: rt_nonfinite.cu
//
// Code generated for Simulink model 'frenet_model'.
//
// Simulink Coder version         : 25.2 (R2025b) 28-Jul-2025
//
// Target selection: ert.tlc
//

extern "C"
{

#include "rt_nonfinite.h"

}

#include <cmath>
#include <limits>

extern "C"
{
  real_T rtNaN { -std::numeric_limits<real_T>::quiet_NaN() };

  real_T rtInf { std::numeric_limits<real_T>::infinity() };

  real_T rtMinusInf { -std::numeric_limits<real_T>::infinity() };
}

extern "C"
{
  // Initialize the rtInf, rtMinusInf, and rtNaN needed by the
  // generated code. NaN is initialized as non-signaling. Assumes IEEE.
  void rt_InitInfAndNaN(size_t realSize)
  {
    (void) (realSize);
  }

  // Test if value is infinite
  boolean_T rtIsInf(real_T value)
  {
    return std::isinf(value);
  }

  // Test if value is not a number
  boolean_T rtIsNaN(real_T value)
  {
    return std::isnan(value);
  }
}

//
// File trailer for generated code.
//
// [EOF]
//
