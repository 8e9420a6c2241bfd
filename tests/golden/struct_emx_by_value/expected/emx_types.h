//
// File: emx_types.h
//
#ifndef EMX_TYPES_H
#define EMX_TYPES_H

// Include Files
#include "rtwtypes.h"

// Type Definitions
#ifndef typedef_struct0_T
#define typedef_struct0_T

typedef struct {
  real_T gain;
  real_T offset;
} struct0_T;

#endif                                 // typedef_struct0_T

#ifndef struct_emxArray_real_T
#define struct_emxArray_real_T

struct emxArray_real_T
{
  real_T *data;
  int32_T *size;
  int32_T allocatedSize;
  int32_T numDimensions;
  boolean_T canFreeData;
};

#endif                                 // struct_emxArray_real_T

#ifndef typedef_emxArray_real_T
#define typedef_emxArray_real_T

typedef struct emxArray_real_T emxArray_real_T;

#endif                                 // typedef_emxArray_real_T
#endif
