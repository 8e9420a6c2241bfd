#include "rtwtypes.h"
void bc(const real_T u[256], boolean_T b[256]);
