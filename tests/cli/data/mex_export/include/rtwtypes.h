//
// rtwtypes.h (MEX target: the fixed-width names come from MATLAB's tmwtypes.h)
//
#pragma once
#include "tmwtypes.h"
#ifndef TRUE
#define TRUE (1U)
#endif
#ifndef FALSE
#define FALSE (0U)
#endif
