//
// File: main.cu
//

// Include Files
#include "main.h"
#include "lay.h"
#include "lay_scale.h"
#include "lay_terminate.h"

// Function Declarations
static void main_lay();
static void main_lay_scale();

// Function Definitions
static void main_lay()
{
  real_T x[64] = {0.0};
  real_T y[64];
  lay(x, y);
}

static void main_lay_scale()
{
  real32_T a[32] = {0.0F};
  real32_T b[32];
  lay_scale(a, 2.0F, b);
}

int32_T main(int32_T, char **)
{
  main_lay();
  main_lay_scale();
  lay_terminate();
  return 0;
}
