//
// File: rt_nonfinite.h
//
// Code generated for Simulink model 'frenet_model'.
//
// Simulink Coder version         : 25.2 (R2025b) 28-Jul-2025
//
// Target selection: ert.tlc
//
#ifndef rt_nonfinite_h_
#define rt_nonfinite_h_
#include <stddef.h>
#include "rtwtypes.h"

#ifdef __cplusplus

extern "C"
{

#endif

  extern real_T rtInf;
  extern real_T rtMinusInf;
  extern real_T rtNaN;
  extern void rt_InitInfAndNaN(size_t realSize);
  extern boolean_T rtIsInf(real_T value);
  extern boolean_T rtIsNaN(real_T value);

#ifdef __cplusplus

}

#endif
#endif                                 // rt_nonfinite_h_

//
// File trailer for generated code.
//
// [EOF]
//
