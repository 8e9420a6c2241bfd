// Deliberately does not compile: the build-failure test checks the log reaches the error detail.
#include "gc2cl_device.h"
__kernel void broken(__global real_T* x) { x[0] = undefined_identifier_gc2cl; }
