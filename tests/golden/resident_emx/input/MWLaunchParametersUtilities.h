// Stand-in for the MathWorks launch-parameter header (written for this test): replaced by
// helper_runtime's MWLaunchParametersUtilities.h, not emitted.
#ifndef MW_LAUNCH_PARAMETERS_STAND_IN
#define MW_LAUNCH_PARAMETERS_STAND_IN
#define MW_LAUNCH_UNSIGNED_TYPE unsigned long long
bool mwGetLaunchParameters(double n, dim3 *grid, dim3 *block,
                           MW_LAUNCH_UNSIGNED_TYPE maxThreads, MW_LAUNCH_UNSIGNED_TYPE maxBlocks);
#endif
