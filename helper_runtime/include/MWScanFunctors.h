// GPU Coder's MWScanFunctors.h holds the Thrust functors its scan utility uses internally; gc2cl's
// MWScanUtility.h needs none, so generated code that includes this header gets nothing from it.
#ifndef GC2CL_MW_SCAN_FUNCTORS_H
#define GC2CL_MW_SCAN_FUNCTORS_H
#endif
