#include "launch_geometry.h"

#include <cstdint>

namespace gc2cl {

cudaError_t make_ndrange(dim3 grid, dim3 block, NdRange* out) {
  const unsigned g[3] = {grid.x, grid.y, grid.z};
  const unsigned b[3] = {block.x, block.y, block.z};
  NdRange r;
  for (int d = 0; d < 3; ++d) {
    if (g[d] == 0 || b[d] == 0) return cudaErrorInvalidConfiguration;
    r.global[d] = static_cast<size_t>(g[d]) * static_cast<size_t>(b[d]);
    r.local[d] = b[d];
  }
  r.work_dim = (r.global[2] != 1 || r.local[2] != 1) ? 3 : (r.global[1] != 1 || r.local[1] != 1) ? 2 : 1;
  *out = r;
  return cudaSuccess;
}

void split_dim0(const NdRange& range, unsigned parts, Chunk* chunks) {
  if (parts == 0) return;
  const size_t local = range.local[0];
  const size_t groups = range.global[0] / local;
  for (unsigned i = 0; i < parts; ++i) {
    const size_t mine = groups > i ? (groups - i + parts - 1) / parts : 0;
    chunks[i].offset0 = (static_cast<size_t>(i) + static_cast<size_t>(parts) * groups) * local;
    chunks[i].global0 = mine * local;
  }
}

bool narrow_for_clusters(NdRange* range, unsigned parts) {
  if (parts < 2 || range->local[1] != 1 || range->local[2] != 1) return false;
  bool narrowed = false;
  while (range->global[0] / range->local[0] < size_t(16) * parts && range->local[0] % 2 == 0 &&
         range->local[0] / 2 >= 32) {
    range->local[0] /= 2;
    narrowed = true;
  }
  return narrowed;
}

bool chunks_fit_size_t(const Chunk* chunks, unsigned parts, unsigned address_bits) {
  if (address_bits >= 64) return true;
  const uint64_t limit = (uint64_t(1) << address_bits) - 1;
  for (unsigned i = 0; i < parts; ++i) {
    if (chunks[i].global0 != 0 && uint64_t(chunks[i].offset0) + chunks[i].global0 - 1 > limit) return false;
  }
  return true;
}

}  // namespace gc2cl
