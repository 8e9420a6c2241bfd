//
// File: lay_terminate.cu
//

// Include Files
#include "lay_terminate.h"

// Function Definitions
void lay_terminate()
{
}
