// MWCUSOLVERUtils.hpp for the CPU reference: GPU Coder's process-wide cuSOLVER handle and its one
// workspace, over the reference's cusolverDn.h (helper_runtime/include's contract: sized by the
// last _bufferSize into getCuSolverWorkspaceReq(), typed by setCuSolverWorkspaceTypeSize, grown
// by cusolverInitWorkspace, never shrunk).
#ifndef GC2CL_REFERENCE_MW_CUSOLVER_UTILS_HPP
#define GC2CL_REFERENCE_MW_CUSOLVER_UTILS_HPP
#define GC2CL_MW_CUSOLVER_UTILS_HPP  // helper_runtime/include's version must not follow

#include "cusolverDn.h"

namespace gc2cl_ref {
struct SolverGlobals {
  cusolverDnHandle_t handle = nullptr;
  void* workspace = nullptr;
  int workspace_size = 0;  // elements allocated
  int workspace_req = 0;   // elements the last _bufferSize asked for
  int workspace_type = 8;  // bytes per element
};
inline SolverGlobals g_solver;
}  // namespace gc2cl_ref

inline void cusolverEnsureInitialization() {
  if (gc2cl_ref::g_solver.handle == nullptr) cusolverDnCreate(&gc2cl_ref::g_solver.handle);
}
inline void cusolverEnsureDestruction() {
  if (gc2cl_ref::g_solver.handle != nullptr) cusolverDnDestroy(gc2cl_ref::g_solver.handle);
  gc2cl_ref::g_solver.handle = nullptr;
}
inline void cusolverDestroyWorkspace() {
  gc2cl_ref::SolverGlobals& g = gc2cl_ref::g_solver;
  if (g.workspace != nullptr) cudaFree(g.workspace);
  g.workspace = nullptr;
  g.workspace_size = 0;
}
inline void cusolverInitWorkspace() {
  gc2cl_ref::SolverGlobals& g = gc2cl_ref::g_solver;
  const long long need = static_cast<long long>(g.workspace_req) * g.workspace_type;
  if (g.workspace != nullptr && need <= static_cast<long long>(g.workspace_size) * g.workspace_type) return;
  cusolverDestroyWorkspace();
  if (cudaMalloc(&g.workspace, static_cast<std::size_t>(need > 0 ? need : 1)) != cudaSuccess) {
    g.workspace = nullptr;
    return;
  }
  g.workspace_size = g.workspace_req;
}
inline cusolverDnHandle_t getCuSolverGlobalHandle() {
  if (gc2cl_ref::g_solver.handle == nullptr) cusolverEnsureInitialization();
  return gc2cl_ref::g_solver.handle;
}
// The spelling some GPU Coder versions use.
inline cusolverDnHandle_t getCusolverGlobalHandle() { return getCuSolverGlobalHandle(); }
inline int* getCuSolverWorkspaceReq() { return &gc2cl_ref::g_solver.workspace_req; }
inline void* getCuSolverWorkspaceBuff() { return gc2cl_ref::g_solver.workspace; }
inline int getCuSolverWorkspaceSize() { return gc2cl_ref::g_solver.workspace_size; }
inline int getCuSolverWorkspaceTypeSize() { return gc2cl_ref::g_solver.workspace_type; }
inline void setCuSolverWorkspaceTypeSize(int input) { gc2cl_ref::g_solver.workspace_type = input; }

#endif  // GC2CL_REFERENCE_MW_CUSOLVER_UTILS_HPP
