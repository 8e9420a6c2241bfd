#ifndef SMALL_H
#define SMALL_H
#include "rtwtypes.h"
extern void small(const real_T x[16], real_T y[16]);
#endif
