// cuda.h for the CPU reference: everything is in cuda_reference.h.
#include "cuda_reference.h"
