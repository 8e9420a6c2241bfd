// MWCUSOLVERUtils.hpp's global handle and workspace. In a file of its own: an export that ships its
// own MWCUSOLVERUtils.cpp links that one, and this archive member is then never pulled in.
#include <cstdio>
#include <cstdlib>

#include "MWCUSOLVERUtils.hpp"

namespace {
cusolverDnHandle_t g_handle = nullptr;
void* g_workspace = nullptr;
int g_workspace_size = 0;   // elements allocated
int g_workspace_req = 0;    // elements the last _bufferSize asked for
int g_workspace_type = 8;   // bytes per element
}  // namespace

void cusolverEnsureInitialization() {
  if (!g_handle && cusolverDnCreate(&g_handle) != CUSOLVER_STATUS_SUCCESS) {
    std::fprintf(stderr, "cusolverEnsureInitialization: cusolverDnCreate failed: %s\n", gc2cl::library_error_detail());
    std::exit(EXIT_FAILURE);
  }
}

void cusolverEnsureDestruction() {
  if (g_handle) cusolverDnDestroy(g_handle);
  g_handle = nullptr;
}

void cusolverDestroyWorkspace() {
  if (g_workspace) cudaFree(g_workspace);
  g_workspace = nullptr;
  g_workspace_size = 0;
}

void cusolverInitWorkspace() {
  // Grown only: a later, smaller request reuses the buffer. The size compared is in bytes, since
  // the element type may change between requests.
  const long long need = static_cast<long long>(g_workspace_req) * g_workspace_type;
  if (g_workspace && need <= static_cast<long long>(g_workspace_size) * g_workspace_type) return;
  cusolverDestroyWorkspace();
  if (cudaMalloc(&g_workspace, static_cast<size_t>(need > 0 ? need : 1)) != cudaSuccess) {
    g_workspace = nullptr;
    return;  // the next solver call reports the missing workspace
  }
  g_workspace_size = g_workspace_req;
}

cusolverDnHandle_t getCuSolverGlobalHandle() {
  // GPU Coder's initialize() calls cusolverEnsureInitialization(); be safe where it was not.
  if (!g_handle) cusolverEnsureInitialization();
  return g_handle;
}
int* getCuSolverWorkspaceReq() { return &g_workspace_req; }
void* getCuSolverWorkspaceBuff() { return g_workspace; }
int getCuSolverWorkspaceSize() { return g_workspace_size; }
int getCuSolverWorkspaceTypeSize() { return g_workspace_type; }
void setCuSolverWorkspaceTypeSize(int input) { g_workspace_type = input; }
