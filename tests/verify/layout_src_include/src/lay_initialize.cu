//
// File: lay_initialize.cu
//

// Include Files
#include "lay_initialize.h"

// Function Definitions
void lay_initialize()
{
}
