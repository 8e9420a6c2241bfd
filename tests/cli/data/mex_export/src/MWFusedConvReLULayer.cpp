// Stand-in for a MathWorks deep-learning layer source (written for this test): reported as a
// library gc2cl does not map, copied unchanged.
#include "cudnn.h"
void MWFusedConvReLULayer_propagate() {}
