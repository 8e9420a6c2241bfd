// Which program sources observe only their global index (block_structure_scan.h), and how a launch
// over sub-devices is narrowed for them (launch_geometry.h).
#include <catch2/catch.hpp>

#include <string>

#include "block_structure_scan.h"
#include "launch_geometry.h"

namespace {
const char* const k_grid_stride = R"(#include "gc2cl_device.h"
__kernel void k(__global real_T* out, const int32_T n) {
  ulong i = mwGetGlobalThreadIndex();
  for (; i < (ulong)n; i += mwGetTotalThreadsLaunched()) out[i] = (real_T)mwGetGlobalThreadIndexInXDimension();
})";

std::string with_body(const std::string& statement) {
  return std::string("#include \"gc2cl_device.h\"\n__kernel void k(__global int* out) {\n  ") + statement + "\n}\n";
}
}  // namespace

TEST_CASE("grid-stride kernels observe only their global index", "[scan]") {
  std::string why = "unset";
  CHECK(gc2cl::observes_only_global_index(k_grid_stride, &why));
  CHECK(why == "unset");
  // Names that merely contain a ruled-out word, and ruled-out names in comments and strings.
  CHECK(gc2cl::observes_only_global_index(with_body("int localCount = 0, my_barrier = 1; out[0] = localCount;")));
  CHECK(gc2cl::observes_only_global_index(with_body("// barrier(CLK_LOCAL_MEM_FENCE); get_local_id(0)\n"
                                                    "/* __local */ printf(\"get_group_id\");")));
  CHECK(gc2cl::observes_only_global_index(with_body("out[get_global_id(0)] = (int)get_global_size(0) + 1.5e3f;")));
}

TEST_CASE("block indices, local memory, barriers and other headers rule it out, naming why", "[scan]") {
  const struct {
    const char* statement;
    const char* reason;
  } cases[] = {
      {"out[0] = (int)get_local_id(0);", "get_local_id"},
      {"out[0] = (int)get_local_size(0);", "get_local_size"},
      {"out[0] = (int)gc2cl_group_id(0);", "gc2cl_group_id"},
      {"out[0] = (int)gc2cl_num_groups(0);", "gc2cl_num_groups"},
      {"out[0] = (int)get_group_id(0);", "get_group_id"},
      {"out[0] = (int)get_num_groups(0);", "get_num_groups"},
      {"barrier(CLK_LOCAL_MEM_FENCE);", "barrier"},
      {"__local int tile[64]; tile[0] = 1;", "__local"},
      {"local int tile[64]; tile[0] = 1;", "local"},
      {"out[0] = mwGetThreadIndexWithinBlock();", "mwGetThreadIndexWithinBlock"},
      {"out[0] = mwGetBlockIndex();", "mwGetBlockIndex"},
      {"out[0] = mwIsLastBlock();", "mwIsLastBlock"},
      {"out[0] = mwGetBlocksPerGrid();", "mwGetBlocksPerGrid"},
      {"out[0] = (int)work_group_reduce_add(1);", "work_group_reduce_add"},
      {"out[0] = (int)gc2cl_ballot(1);", "gc2cl_ballot"},
      {"#define TID get_local_id(0)\nout[0] = TID;", "get_local_id"},
  };
  for (const auto& c : cases) {
    std::string why;
    INFO(c.statement);
    CHECK_FALSE(gc2cl::observes_only_global_index(with_body(c.statement), &why));
    CHECK(why == c.reason);
  }
  std::string why;
  CHECK_FALSE(gc2cl::observes_only_global_index(std::string("#include \"helpers.h\"\n") + k_grid_stride, &why));
  CHECK(why == "#include \"helpers.h\"");
}

TEST_CASE("a launch over sub-devices is narrowed to 16 work-groups a sub-device, at least 32 wide", "[geometry]") {
  gc2cl::NdRange frenet;  // 4,000 candidates: 8 blocks of 512
  frenet.global[0] = 4096;
  frenet.local[0] = 512;
  gc2cl::NdRange r = frenet;
  CHECK(gc2cl::narrow_for_clusters(&r, 2));
  CHECK(r.local[0] == 128);
  CHECK(r.global[0] == 4096);
  r = frenet;
  CHECK(gc2cl::narrow_for_clusters(&r, 4));
  CHECK(r.local[0] == 64);
  r = frenet;
  CHECK_FALSE(gc2cl::narrow_for_clusters(&r, 1));  // the whole device: PoCL shares work-groups out itself
  CHECK(r.local[0] == 512);

  gc2cl::NdRange many;  // already 64 work-groups for 2 sub-devices
  many.global[0] = 64 * 256;
  many.local[0] = 256;
  CHECK_FALSE(gc2cl::narrow_for_clusters(&many, 2));

  gc2cl::NdRange odd;  // 96 halves to 48, then 24 would be below 32
  odd.global[0] = 96;
  odd.local[0] = 96;
  CHECK(gc2cl::narrow_for_clusters(&odd, 2));
  CHECK(odd.local[0] == 48);
  gc2cl::NdRange small;
  small.global[0] = 32;
  small.local[0] = 32;
  CHECK_FALSE(gc2cl::narrow_for_clusters(&small, 2));

  gc2cl::NdRange two_d;  // a 2-D block is linearised by mwGetGlobalThreadIndex: never narrowed
  two_d.work_dim = 2;
  two_d.global[0] = 512;
  two_d.local[0] = 256;
  two_d.global[1] = 4;
  two_d.local[1] = 2;
  CHECK_FALSE(gc2cl::narrow_for_clusters(&two_d, 2));
  CHECK(two_d.local[0] == 256);
}
