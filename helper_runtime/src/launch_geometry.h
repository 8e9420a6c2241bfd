// NDRange geometry of a launch: CUDA grid/block → OpenCL global/local sizes, and the split of one
// launch over N sub-devices ("clusters") along dimension 0. Pure C++, no OpenCL.
#ifndef GC2CL_RUNTIME_LAUNCH_GEOMETRY_H
#define GC2CL_RUNTIME_LAUNCH_GEOMETRY_H

#include <cstddef>

#include "opencl_helper.h"

namespace gc2cl {

struct NdRange {
  unsigned work_dim = 1;  // 1, 2 or 3: trailing dimensions of size 1 are dropped
  size_t global[3] = {1, 1, 1};
  size_t local[3] = {1, 1, 1};
};

// global = grid * block per dimension, local = block. cudaErrorInvalidConfiguration if any
// dimension is 0 (CUDA rejects those launches too).
cudaError_t make_ndrange(dim3 grid, dim3 block, NdRange* out);

// One of N interleaved chunks of dimension 0, as enqueued on sub-device `index`:
// global_offset[0] = offset0, global[0] = global0 (other dimensions unchanged); global0 == 0: the
// launch has fewer work-groups than sub-devices and this one gets none (nothing is enqueued).
struct Chunk {
  size_t offset0 = 0;
  size_t global0 = 0;
};

// Splits the G = range.global[0] / range.local[0] work-groups over `parts` = N sub-devices without
// padding: chunk i runs the launch's work-groups i, i + N, i + 2N, ... below G, i.e. ceil((G - i)/N)
// of them. Its global offset carries what the device side needs to recover the launch's own grid,
// (i + N * G) * local[0]: gc2cl_device.h decodes i = offset/local % N and G = offset/local / N, so
// gridDim and mwIsLastBlock see the real grid and no surplus block ever runs.
// Writes `parts` chunks to `chunks` (capacity >= parts).
void split_dim0(const NdRange& range, unsigned parts, Chunk* chunks);

// For a kernel that observes only its global index (block_structure_scan.h): halves local[0] while
// the launch has fewer than 16 work-groups per sub-device and the halved size stays a whole number
// of at least 32 (global[0] is unchanged, so is every global index and the grid stride). Few wide
// work-groups share out unevenly over the sub-devices: GPU Coder's 512-wide blocks give the Frenet
// case 8 at 4,000 candidates, 4 a sub-device. Only blocks of one dimension (local[1] = local[2] = 1)
// are narrowed: mwGetGlobalThreadIndex linearises the block, which narrowing x would reorder.
// Returns whether it narrowed.
bool narrow_for_clusters(NdRange* range, unsigned parts);

// Whether every enqueued chunk's offset + size stays within a device size_t of `address_bits` (32 or
// 64): the encoded offsets grow with (sub-devices x work-groups x block size).
bool chunks_fit_size_t(const Chunk* chunks, unsigned parts, unsigned address_bits);

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_LAUNCH_GEOMETRY_H
