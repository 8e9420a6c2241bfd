#include "small.h"
int main()
{
  real_T x[16] = {0};
  real_T y[16];
  small(x, y);
  return 0;
}
