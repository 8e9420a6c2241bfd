// MWCUSOLVERUtils.hpp (gc2cl host emulation): GPU Coder's process-wide cuSOLVER handle and the one
// device workspace its code sizes with *_bufferSize (into getCuSolverWorkspaceReq()), types with
// setCuSolverWorkspaceTypeSize and allocates with cusolverInitWorkspace (grown, never shrunk).
// Implemented in gc2cl::solver (mw_cusolver_utils.cc).
#ifndef GC2CL_MW_CUSOLVER_UTILS_HPP
#define GC2CL_MW_CUSOLVER_UTILS_HPP

#include "cusolverDn.h"

void cusolverEnsureInitialization();
void cusolverEnsureDestruction();
void cusolverDestroyWorkspace();
void cusolverInitWorkspace();
cusolverDnHandle_t getCuSolverGlobalHandle();
// The spelling some GPU Coder versions use.
inline cusolverDnHandle_t getCusolverGlobalHandle() { return getCuSolverGlobalHandle(); }
int* getCuSolverWorkspaceReq();
void* getCuSolverWorkspaceBuff();
int getCuSolverWorkspaceSize();
int getCuSolverWorkspaceTypeSize();
void setCuSolverWorkspaceTypeSize(int input);

#endif  // GC2CL_MW_CUSOLVER_UTILS_HPP
