#include "fft_layout.h"

namespace gc2cl {
namespace fft {
namespace {

// Strides of a layout whose dimensions (cuFFT order, n[0] slowest) are embedded in `embed`.
std::vector<size_t> strides_for(const std::vector<size_t>& embed_cufft_order, size_t stride) {
  std::vector<size_t> s(embed_cufft_order.size());
  size_t step = stride;
  for (size_t d = 0; d < s.size(); ++d) {  // d in clFFT order
    s[d] = step;
    step *= embed_cufft_order[embed_cufft_order.size() - 1 - d];
  }
  return s;
}

}  // namespace

size_t element_bytes(const FftLayout& layout, bool output) {
  const bool real = output ? layout.kind == Kind::c2r : layout.kind == Kind::r2c;
  const size_t scalar = layout.double_precision ? sizeof(double) : sizeof(float);
  return real ? scalar : 2 * scalar;
}

size_t extent(const FftLayout& layout, const Side& side, bool output) {
  // The complex side of a real transform holds n / 2 + 1 elements along the fastest dimension.
  const bool half = (output && layout.kind == Kind::r2c) || (!output && layout.kind == Kind::c2r);
  size_t last = 0;
  for (size_t d = 0; d < layout.lengths.size(); ++d) {
    const size_t len = d == 0 && half ? layout.lengths[0] / 2 + 1 : layout.lengths[d];
    last += (len - 1) * side.strides[d];
  }
  return (layout.batch - 1) * side.distance + last + 1;
}

std::string make_layout(int rank, const int* n, const int* inembed, int istride, int idist, const int* onembed,
                        int ostride, int odist, cufftType type, int batch, bool in_place, FftLayout* out) {
  if (rank < 1 || rank > 3 || !n) return "rank must be 1, 2 or 3";
  if (batch < 1) return "batch must be at least 1";
  FftLayout l;
  l.type = type;
  switch (type) {
    case CUFFT_C2C: l.kind = Kind::c2c; break;
    case CUFFT_Z2Z: l.kind = Kind::c2c; l.double_precision = true; break;
    case CUFFT_R2C: l.kind = Kind::r2c; break;
    case CUFFT_D2Z: l.kind = Kind::r2c; l.double_precision = true; break;
    case CUFFT_C2R: l.kind = Kind::c2r; break;
    case CUFFT_Z2D: l.kind = Kind::c2r; l.double_precision = true; break;
    default: return "unknown cufftType";
  }
  std::vector<size_t> dims(static_cast<size_t>(rank));
  for (int d = 0; d < rank; ++d) {
    if (n[d] < 1) return "every n[i] must be at least 1";
    dims[d] = static_cast<size_t>(n[d]);
  }
  l.lengths.assign(dims.rbegin(), dims.rend());
  l.batch = static_cast<size_t>(batch);
  const size_t last = dims.back();
  const size_t half = last / 2 + 1;
  // The packed shape of each side (cuFFT order), then strides from it.
  std::vector<size_t> real_shape = dims, complex_shape = dims;
  complex_shape.back() = l.kind == Kind::c2c ? last : half;
  if (l.kind != Kind::c2c && in_place) real_shape.back() = 2 * half;
  auto product = [](const std::vector<size_t>& v) {
    size_t p = 1;
    for (size_t x : v) p *= x;
    return p;
  };
  const std::vector<size_t>& in_shape = l.kind == Kind::r2c ? real_shape : complex_shape;
  const std::vector<size_t>& out_shape = l.kind == Kind::c2r ? real_shape : complex_shape;
  l.basic = inembed == nullptr || onembed == nullptr;  // cuFFT ignores both when either is null
  if (l.basic) {
    l.in.strides = strides_for(in_shape, 1);
    l.in.distance = product(in_shape);
    l.out.strides = strides_for(out_shape, 1);
    l.out.distance = product(out_shape);
  } else {
    if (istride < 1 || ostride < 1 || idist < 1 || odist < 1) return "strides and distances must be at least 1";
    std::vector<size_t> ie(dims.size()), oe(dims.size());
    for (int d = 0; d < rank; ++d) {
      if (inembed[d] < 1 || onembed[d] < 1) return "inembed / onembed entries must be at least 1";
      ie[d] = static_cast<size_t>(inembed[d]);
      oe[d] = static_cast<size_t>(onembed[d]);
    }
    l.in.strides = strides_for(ie, static_cast<size_t>(istride));
    l.in.distance = static_cast<size_t>(idist);
    l.out.strides = strides_for(oe, static_cast<size_t>(ostride));
    l.out.distance = static_cast<size_t>(odist);
  }
  *out = l;
  return "";
}

}  // namespace fft
}  // namespace gc2cl
