//
// File: weigh_emxutil.h
//
// GPU Coder version                    : 2.3
//
#ifndef WEIGH_EMXUTIL_H
#define WEIGH_EMXUTIL_H

// Include Files
#include <stddef.h>
#include "rtwtypes.h"
#include "weigh_types.h"

// Function Declarations
extern void emxEnsureCapacity_real_T(emxArray_real_T *emxArray, int32_T oldNumel);

#endif
