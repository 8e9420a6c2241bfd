// Span: a half-open byte range [begin, end) into one text. The one position type the engine uses.
#pragma once
#include <cstddef>

namespace gc2cl {

struct Span {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t size() const { return end - begin; }
  bool empty() const { return begin == end; }
  bool overlaps(const Span& other) const { return begin < other.end && other.begin < end; }
};

}  // namespace gc2cl
