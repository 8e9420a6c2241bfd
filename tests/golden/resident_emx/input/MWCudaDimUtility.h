// Stand-in for the MathWorks runtime header an R2019b export ships (written for this test, not
// MathWorks' file): gc2cl must replace it by helper_runtime's own and not emit it.
#ifndef MW_CUDA_DIM_UTILITY_STAND_IN
#define MW_CUDA_DIM_UTILITY_STAND_IN
#define MW_GC_DEVICE __device__
static MW_GC_DEVICE unsigned long long mwGetGlobalThreadIndex();
#endif
