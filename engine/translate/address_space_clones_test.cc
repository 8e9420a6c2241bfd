// Address-space clones of __device__ helpers: which calls make a clone, its signature, and what is
// reported. Results on a device: tests/golden/helper_address_spaces (run_main.cc).
#include <catch2/catch.hpp>

#include "translate/split_for_test.h"

using namespace gc2cl;


TEST_CASE("address-space clones: one per combination used, calls renamed, kernel buffers unchanged") {
  const Split o = split(R"(
static __device__ float first(const float v[])
{
  return v[0];
}
static __global__ __launch_bounds__(32, 1) void k(const float x[32], float y[32])
{
  __shared__ float tile[32];
  float own[2];
  own[0] = x[0];
  tile[0] = x[1];
  y[0] = first(tile) + first(own) + first(x) + first(&tile[1]);
}
)");
  CHECK(o.result.kernels.at(0).status == "translated");
  CHECK(o.device.find("float first_as_l(__local const float *v)") != std::string::npos);
  CHECK(o.device.find("float first_as_p(__private const float *v)") != std::string::npos);
  CHECK(o.device.find("y[0] = first_as_l(tile) + first_as_p(own) + first(x) + first_as_l(&tile[1]);") !=
        std::string::npos);
}

TEST_CASE("address-space clones: an overloaded helper given local memory is reported") {
  const Split o = split(R"(
static __device__ float first(const float v[])
{
  return v[0];
}
static __device__ int first(const int v[])
{
  return v[0];
}
static __global__ __launch_bounds__(32, 1) void k(float y[32])
{
  __shared__ float tile[32];
  tile[0] = 1.0F;
  y[0] = first(tile);
}
)");
  CHECK(o.result.kernels.at(0).status == "unsupported");
  CHECK(o.result.kernels.at(0).reason ==
        "calls the overloaded helper 'first' with a pointer to __local memory; overloaded helpers "
        "are not cloned per address space");
}
