//
// File: chartsum.h
//
// GPU Coder version                    : 24.2
//
#ifndef CHARTSUM_H
#define CHARTSUM_H

#include "rtwtypes.h"
#include <cstddef>
#include <cstdlib>

extern void chartsum(const real_T x[3000], real_T partial[12]);

#endif
