// Stand-in for the MathWorks thread-index header an export ships (written for this test): gc2cl
// replaces it with helper_runtime's MWCudaDimUtility.hpp and does not emit it.
#pragma once
#define MW_GC_DEVICE __device__
static MW_GC_DEVICE unsigned long long mwGetGlobalThreadIndex();
