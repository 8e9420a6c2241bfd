// coder::gpu_array<T, N>, the device-side dynamic array of R2023b+ GPU Coder output (MATLAB ships
// the real header; exports do not carry it). Its memory comes from cudaMalloc, so on OpenCL it is
// a pointer-table handle (gc2cl translates kernel parameters of this type to NAME_data plus N
// sizes, and launches pass data() and size(k)); in the CPU reference it is host memory. Copies
// are shallow views, as a kernel argument by value must be; the array that allocated frees.
#pragma once
#include <cstddef>
#include <utility>

#include "coder_array.h"
#include "opencl_helper.h"  // CUDA runtime emulation (the CPU reference's stands in for it)

namespace coder {

template <typename T, int N>
class gpu_array {
  static_assert(N >= 1, "coder::gpu_array needs at least one dimension");

 public:
  gpu_array() {
    for (int k = 0; k < N; ++k) size_[k] = 0;
  }
  gpu_array(const gpu_array& other) { view(other); }
  gpu_array& operator=(const gpu_array& other) {
    if (this != &other) {
      release();
      view(other);
    }
    return *this;
  }
  ~gpu_array() { release(); }

  template <typename... Dims>
  void set_size(Dims... dims) {
    static_assert(sizeof...(Dims) == N, "set_size takes one size per dimension");
    const SizeType sizes[N] = {static_cast<SizeType>(dims)...};
    resize(sizes);
  }
  // Sizes taken from a host array: gpu.set_size(&cpu).
  template <typename A>
  void set_size(A* host) {  // A may be const: one overload for both
    SizeType sizes[N];
    for (int k = 0; k < N; ++k) sizes[k] = host->size(k);
    resize(sizes);
  }

  SizeType size(SizeType k) const { return size_[k]; }
  const SizeType* size() const { return size_; }
  SizeType numel() const {
    SizeType n = 1;
    for (int k = 0; k < N; ++k) n *= size_[k];
    return n;
  }
  T* data() const { return data_; }
  // Device code's element access (the CPU reference runs kernels on host memory).
  T& operator[](SizeType i) const { return data_[i]; }

 private:
  void resize(const SizeType* sizes) {
    for (int k = 0; k < N; ++k) size_[k] = sizes[k];
    const SizeType n = numel();
    if (n <= capacity_ && owner_) return;
    release();
    const std::size_t bytes = sizeof(T) * static_cast<std::size_t>(n > 0 ? n : 1);
    void* p = nullptr;
    cudaMalloc(&p, bytes);
    data_ = static_cast<T*>(p);
    capacity_ = n;
    owner_ = true;
  }
  void view(const gpu_array& other) {
    data_ = other.data_;
    for (int k = 0; k < N; ++k) size_[k] = other.size_[k];
    capacity_ = other.capacity_;
    owner_ = false;
  }
  void release() {
    if (owner_ && data_ != nullptr) cudaFree(data_);
    data_ = nullptr;
    capacity_ = 0;
    owner_ = false;
  }

  T* data_ = nullptr;
  SizeType size_[N];
  SizeType capacity_ = 0;
  bool owner_ = false;
};

template <typename Host, int... K>
void set_size_from(Host& cpu, const SizeType* sizes, std::integer_sequence<int, K...>) {
  cpu.set_size(sizes[K]...);
}

// Host -> device: the device array takes the host array's sizes and elements.
template <typename T, int N, typename Host>
void arrayCopyCpuToGpu(gpu_array<T, N>& gpu, const Host& cpu) {
  gpu.set_size(&cpu);
  if (cpu.numel() > 0)
    cudaMemcpy(gpu.data(), cpu.data(), sizeof(T) * static_cast<std::size_t>(cpu.numel()),
               cudaMemcpyHostToDevice);
}

// Device -> host: the host array takes the device array's sizes (when they differ) and elements.
template <typename Host, typename T, int N>
void arrayCopyGpuToCpu(Host& cpu, const gpu_array<T, N>& gpu) {
  bool same = true;
  for (int k = 0; k < N; ++k) same = same && cpu.size(k) == gpu.size(k);
  if (!same) {
    SizeType sizes[N];
    for (int k = 0; k < N; ++k) sizes[k] = gpu.size(k);
    set_size_from(cpu, sizes, std::make_integer_sequence<int, N>{});
  }
  if (gpu.numel() > 0)
    cudaMemcpy(cpu.data(), gpu.data(), sizeof(T) * static_cast<std::size_t>(gpu.numel()),
               cudaMemcpyDeviceToHost);
}

}  // namespace coder
