// Shared by the library emulation tests: device arrays placed at an offset inside a larger
// allocation (so every call is checked away from offset 0), seeded random data, and the error
// measure the tolerances are stated in (max |got - want| / max |want|).
#ifndef GC2CL_LIBRARY_TEST_UTIL_H
#define GC2CL_LIBRARY_TEST_UTIL_H

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <random>
#include <vector>

#include "opencl_helper.h"

// `count` elements of T at `offset` elements into an allocation with `slack` more elements after.
template <class T> class DeviceArray {
 public:
  DeviceArray(size_t count, size_t offset = 3, size_t slack = 5) : m_count(count), m_offset(offset) {
    m_ok = cudaMalloc(&m_base, (offset + count + slack) * sizeof(T)) == cudaSuccess;
  }
  ~DeviceArray() { cudaFree(m_base); }
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  bool ok() const { return m_ok; }
  T* get() const { return static_cast<T*>(m_base) + m_offset; }
  bool upload(const std::vector<T>& host) {
    return cudaMemcpy(get(), host.data(), m_count * sizeof(T), cudaMemcpyHostToDevice) == cudaSuccess;
  }
  std::vector<T> download() const {
    std::vector<T> host(m_count);
    if (cudaMemcpy(host.data(), get(), m_count * sizeof(T), cudaMemcpyDeviceToHost) != cudaSuccess) host.clear();
    return host;
  }

 private:
  void* m_base = nullptr;
  size_t m_count;
  size_t m_offset;
  bool m_ok = false;
};

template <class T> struct Real { using type = T; };
template <class T> struct Real<std::complex<T>> { using type = T; };

template <class T> T random_value(std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  if constexpr (std::is_same_v<T, std::complex<float>> || std::is_same_v<T, std::complex<double>>) {
    using R = typename Real<T>::type;
    const R re = static_cast<R>(d(rng));
    const R im = static_cast<R>(d(rng));
    return T(re, im);
  } else {
    return static_cast<T>(d(rng));
  }
}

template <class T> std::vector<T> random_vector(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<T> v(n);
  for (auto& x : v) x = random_value<T>(rng);
  return v;
}

// max |got - want| / max(max |want|, tiny); infinity when the sizes differ.
template <class T> double relative_error(const std::vector<T>& got, const std::vector<T>& want) {
  if (got.size() != want.size()) return INFINITY;
  double diff = 0, scale = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    diff = std::max(diff, static_cast<double>(std::abs(got[i] - want[i])));
    scale = std::max(scale, static_cast<double>(std::abs(want[i])));
  }
  return diff / std::max(scale, 1e-300);
}

// The stated tolerances: 1e-12 relative in double, 1e-5 in single precision.
template <class T> constexpr double tolerance() {
  return sizeof(typename Real<T>::type) == 8 ? 1e-12 : 1e-5;
}

#endif  // GC2CL_LIBRARY_TEST_UTIL_H
