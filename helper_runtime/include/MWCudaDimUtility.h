// MWCudaDimUtility.h (gc2cl host emulation): the .h spelling some GPU Coder releases include.
#include "MWCudaDimUtility.hpp"
