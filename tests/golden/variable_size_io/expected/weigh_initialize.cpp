//
// File: weigh_initialize.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "opencl_helper.h"
#include "weigh_initialize.h"

// Function Definitions
void weigh_initialize()
{
}
