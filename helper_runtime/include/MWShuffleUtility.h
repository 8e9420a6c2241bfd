// GPU Coder's MWShuffleUtility.h holds the index-sequence and transpose ("shuffle") kernels its
// Thrust scan and sort utilities use internally (createSeq*, shuffleColMajor/RowMajor,
// calc*StrideAndDim); generated code reaches them only through those utilities. gc2cl's
// MWScanUtility.h and MWSortWithIndexUtility.h lay their lines out without a shuffle, so this
// stand-in declares nothing: an export that called a shuffle helper itself would fail to compile
// here, naming it, rather than run something else.
#ifndef GC2CL_MW_SHUFFLE_UTILITY_H
#define GC2CL_MW_SHUFFLE_UTILITY_H
#endif
