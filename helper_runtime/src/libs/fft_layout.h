// cuFFT's data layouts in clFFT's terms: from cufftPlanMany's arguments to lengths (fastest
// dimension first, as clFFT counts), element strides and distances for the input and output side,
// and how many elements each side spans. Pure C++.
#ifndef GC2CL_RUNTIME_FFT_LAYOUT_H
#define GC2CL_RUNTIME_FFT_LAYOUT_H

#include <cstddef>
#include <string>
#include <vector>

#include "cufft.h"

namespace gc2cl {
namespace fft {

enum class Kind { c2c, r2c, c2r };

struct Side {
  std::vector<size_t> strides;  // per clFFT dimension, in elements of that side's type
  size_t distance = 0;          // between batches, in elements
};

struct FftLayout {
  cufftType type = CUFFT_C2C;
  Kind kind = Kind::c2c;
  bool double_precision = false;
  std::vector<size_t> lengths;  // clFFT order: lengths[0] is cuFFT's n[rank - 1]
  size_t batch = 1;
  Side in, out;
  bool basic = true;  // inembed == nullptr: cuFFT's packed layout
};

// Elements one side spans: (batch - 1) * distance + the last element's index + 1.
size_t extent(const FftLayout& layout, const Side& side, bool output);
// Fills *out from cuFFT's arguments; an error text (empty on success) otherwise. `in_place`
// changes the packed layout of real transforms: cuFFT pads real rows to 2 * (n / 2 + 1) then.
std::string make_layout(int rank, const int* n, const int* inembed, int istride, int idist, const int* onembed,
                        int ostride, int odist, cufftType type, int batch, bool in_place, FftLayout* out);
size_t element_bytes(const FftLayout& layout, bool output);

}  // namespace fft
}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_FFT_LAYOUT_H
