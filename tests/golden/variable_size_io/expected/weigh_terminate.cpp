//
// File: weigh_terminate.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "opencl_helper.h"
#include "weigh_terminate.h"

// Function Definitions
void weigh_terminate()
{
}
