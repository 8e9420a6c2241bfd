// The C and C++ standard headers nvcc brings into every .cu before its first line (through
// cuda_runtime.h; listed from `nvcc -E` of an empty .cu, CUDA 13.0). Generated code relies on
// them without including them (clock() and CLOCKS_PER_SEC, printf, memcpy, std::abs, ...), so both
// the translation's host code (opencl_helper.h) and verify's CPU reference (cuda_reference.h)
// include the same set.
#ifndef GC2CL_CUDA_STD_HEADERS_H
#define GC2CL_CUDA_STD_HEADERS_H

#include <assert.h>
#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>

#ifdef __cplusplus
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>
#endif

#endif  // GC2CL_CUDA_STD_HEADERS_H
