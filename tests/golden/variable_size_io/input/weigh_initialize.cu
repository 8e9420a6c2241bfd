//
// File: weigh_initialize.cu
//
// GPU Coder version                    : 2.3
//

// Include Files
#include "weigh_initialize.h"

// Function Definitions
void weigh_initialize()
{
}
