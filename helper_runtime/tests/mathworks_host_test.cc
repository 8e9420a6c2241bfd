// The MathWorks host headers against the real runtime: what GPU Coder's generated host code calls.
#include <catch2/catch.hpp>

#include "MWCudaDimUtility.hpp"
#include "MWCudaMemoryFunctions.hpp"
#include "MWErrorCodeUtils.hpp"
#include "MWLaunchParametersUtilities.hpp"
#include "MWMemoryManager.hpp"
#include "opencl_helper.h"
#include "test_env.h"

#include <cstdio>
#include <cstdlib>

// As GPU Coder generates them into the .cu (static, beside MWErrorCodeUtils.hpp): the header must
// leave these names to the export, or this TU does not compile.
static void raiseCudaError(int errCode, const char* file, unsigned int line, const char* errName,
                           const char* errString) {
  std::fprintf(stderr, "%s:%u: CUDA error %d (%s): %s\n", file, line, errCode, errName, errString);
  std::exit(EXIT_FAILURE);
}
static void checkCudaError(cudaError_t errCode, const char* file, unsigned int line) {
  if (errCode != cudaSuccess) {
    raiseCudaError(errCode, file, line, cudaGetErrorName(errCode), cudaGetErrorString(errCode));
  }
}

TEST_CASE("memory manager and error-check helpers", "[cl][mathworks]") {
  ScopedEnv env({});
  REQUIRE(mwMemoryManagerInit(256U, 0U, 8U, 2048U) == cudaSuccess);
  double (*gpu_x)[100];
  checkCudaError(mwCudaMalloc(&gpu_x, 800ULL), __FILE__, __LINE__);  // returns: no error
  checkCudaError(cudaMemset(*gpu_x, 0, 800ULL), __FILE__, __LINE__);
  double host[100];
  checkCudaError(cudaMemcpy(host, *gpu_x, 800ULL, cudaMemcpyDeviceToHost), __FILE__, __LINE__);
  CHECK(host[99] == 0.0);
  checkCudaError(mwCudaFree(*gpu_x), __FILE__, __LINE__);
  CHECK(mwCudaFree(*gpu_x) == cudaErrorInvalidDevicePointer);
  checkCudaError(cudaGetLastError() == cudaErrorInvalidDevicePointer ? cudaSuccess : cudaErrorUnknown, __FILE__,
                 __LINE__);
  CHECK(mwMemoryManagerTerminate() == cudaSuccess);
}

TEST_CASE("a generated-style guarded launch", "[cl][mathworks]") {
  ScopedEnv env({});
  double* gpu = nullptr;
  cudaMalloc(&gpu, 700 * sizeof(double));
  cudaMemset(gpu, 0, 700 * sizeof(double));
  dim3 grid, block;
  bool validLaunchParams = mwGetLaunchParameters1D(0.0, &grid, &block, 1024U, 65535U);
  if (validLaunchParams) {  // n = 0: skipped
    gc2cl::launch(k_test_program, "scale", grid, block, {});
  }
  validLaunchParams = mwGetLaunchParameters1D(700.0, &grid, &block, 1024U, 65535U);
  REQUIRE(validLaunchParams);
  gc2cl::launch(k_test_program, "scale", grid, block,
                {gc2cl::global_arg(gpu), gc2cl::scalar_arg<double>(2.0), gc2cl::scalar_arg<int>(700)});
  checkCudaError(cudaGetLastError(), __FILE__, __LINE__);
}

