// coder::array<T, N>, the dynamic array of R2020b+ generated C++ (MATLAB ships the real header in
// extern/include/coder/coder_array/; an export that carries its own coder_array.h uses that one,
// found first). This stand-in gives generated host code what it calls: set_size, size(k), size(),
// numel, data, operator[], at, set (borrowed data), clear, reshape, iteration; copies are deep.
#pragma once
#include <cstring>
#include <initializer_list>
#include <type_traits>
#include <utility>

#include "rtwtypes.h"  // the export's own, as the real header includes it

namespace coder {

#ifndef CODER_ARRAY_SIZE_TYPE_DEFINED
typedef int32_T SizeType;
#endif

template <typename T, int N>
class array {
  static_assert(N >= 1, "coder::array needs at least one dimension");

 public:
  array() { std::memset(size_, 0, sizeof size_); }
  array(const array& other) : array() { *this = other; }
  array(array&& other) noexcept : array() { swap(other); }
  // Borrows `data` (not copied, not freed) with the given sizes.
  array(T* data, const SizeType* sizes) : array() {
    data_ = data;
    std::memcpy(size_, sizes, sizeof size_);
    capacity_ = numel();
    owner_ = false;
  }
  ~array() { release(); }

  array& operator=(const array& other) {
    if (this == &other) return *this;
    std::memcpy(size_, other.size_, sizeof size_);
    reserve(other.numel(), false);
    for (SizeType i = 0; i < other.numel(); ++i) data_[i] = other.data_[i];
    return *this;
  }
  array& operator=(array&& other) noexcept {
    swap(other);
    return *this;
  }

  template <typename... Dims>
  void set_size(Dims... dims) {
    static_assert(sizeof...(Dims) == N, "set_size takes one size per dimension");
    const SizeType old = numel();
    const SizeType sizes[N] = {static_cast<SizeType>(dims)...};
    std::memcpy(size_, sizes, sizeof size_);
    reserve(numel(), true, old);
  }
  template <typename... Dims>
  void set(T* data, Dims... dims) {
    static_assert(sizeof...(Dims) == N, "set takes one size per dimension");
    release();
    const SizeType sizes[N] = {static_cast<SizeType>(dims)...};
    std::memcpy(size_, sizes, sizeof size_);
    data_ = data;
    capacity_ = numel();
    owner_ = false;
  }
  template <typename... Dims>
  array<T, static_cast<int>(sizeof...(Dims))> reshape(Dims... dims) const {
    const SizeType sizes[sizeof...(Dims)] = {static_cast<SizeType>(dims)...};
    return array<T, static_cast<int>(sizeof...(Dims))>(data_, sizes);
  }

  SizeType size(SizeType k) const { return size_[k]; }
  const SizeType* size() const { return size_; }
  SizeType numel() const {
    SizeType n = 1;
    for (int k = 0; k < N; ++k) n *= size_[k];
    return n;
  }
  bool is_empty() const { return numel() == 0; }
  SizeType capacity() const { return capacity_; }
  bool is_owner() const { return owner_; }
  void no_free() { owner_ = false; }
  void clear() {
    release();
    std::memset(size_, 0, sizeof size_);
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](SizeType i) { return data_[i]; }
  const T& operator[](SizeType i) const { return data_[i]; }
  // Column-major, as MATLAB: at(i0, i1, ...) = data[i0 + size0 * (i1 + size1 * ...)].
  template <typename... Index>
  T& at(Index... index) {
    return data_[linear(index...)];
  }
  template <typename... Index>
  const T& at(Index... index) const {
    return data_[linear(index...)];
  }
  template <typename... Index>
  SizeType index(Index... index) const {
    return linear(index...);
  }
  T* begin() { return data_; }
  T* end() { return data_ + numel(); }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + numel(); }

 private:
  template <typename... Index>
  SizeType linear(Index... index) const {
    const SizeType idx[] = {static_cast<SizeType>(index)...};
    SizeType at = 0, stride = 1;
    for (std::size_t k = 0; k < sizeof...(Index); ++k) {
      at += idx[k] * stride;
      stride *= k < static_cast<std::size_t>(N) ? size_[k] : 1;
    }
    return at;
  }
  // Room for `n` elements; keeps the first `keep` (set_size) when it grows.
  void reserve(SizeType n, bool preserve, SizeType keep = 0) {
    if (n <= capacity_ && (owner_ || data_ == nullptr || !preserve)) return;
    SizeType cap = capacity_ < 16 ? 16 : capacity_;
    while (cap < n) cap *= 2;
    T* fresh = new T[static_cast<std::size_t>(cap)]();
    if (preserve && data_ != nullptr)
      for (SizeType i = 0; i < keep && i < n; ++i) fresh[i] = data_[i];
    release();
    data_ = fresh;
    capacity_ = cap;
    owner_ = true;
  }
  void release() {
    if (owner_) delete[] data_;
    data_ = nullptr;
    capacity_ = 0;
    owner_ = true;
  }
  void swap(array& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(capacity_, other.capacity_);
    std::swap(owner_, other.owner_);
    for (int k = 0; k < N; ++k) std::swap(size_[k], other.size_[k]);
  }

  T* data_ = nullptr;
  SizeType size_[N];
  SizeType capacity_ = 0;
  bool owner_ = true;
};

}  // namespace coder
