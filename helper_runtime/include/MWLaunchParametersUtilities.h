// MWLaunchParametersUtilities.h (gc2cl host emulation): the .h spelling some GPU Coder releases include.
#include "MWLaunchParametersUtilities.hpp"
