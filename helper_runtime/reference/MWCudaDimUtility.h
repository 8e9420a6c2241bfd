// MWCudaDimUtility.h for the CPU reference.
#include "MWCudaDimUtility.hpp"
