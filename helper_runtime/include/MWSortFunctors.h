// GPU Coder's MWSortFunctors.h holds the Thrust comparison functors its sort utility uses
// internally; gc2cl's MWSortWithIndexUtility.h needs none, so this stand-in declares nothing.
#ifndef GC2CL_MW_SORT_FUNCTORS_H
#define GC2CL_MW_SORT_FUNCTORS_H
#endif
