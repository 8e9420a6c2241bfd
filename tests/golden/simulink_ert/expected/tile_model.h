//
// File: tile_model.h
//
// Code generated for Simulink model 'tile_model'.
//
// Target selection: ert.tlc
//
#ifndef tile_model_h_
#define tile_model_h_
#include "rtwtypes.h"
#include "tile_model_types.h"

extern void tile_model(const emxArray_real32_T_tile_model_T *u,
  emxArray_real32_T_tile_model_T *y, emxArray_int32_T_tile_mod_T *idx,
  real32_T sums[64]);

#endif                                 // tile_model_h_
