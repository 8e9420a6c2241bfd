// The CUDA memory API semantics over a host-memory fake backend: no OpenCL involved.
#include <catch2/catch.hpp>

#include <cstring>
#include <memory>
#include <set>
#include <vector>

#include "address_space.h"
#include "device_memory.h"
#include "error_state.h"

namespace {

class FakeBackend : public gc2cl::MemoryBackend {
 public:
  cudaError_t create_buffer(size_t bytes, gc2cl::BufferHandle* out) override {
    if (bytes > m_limit) return gc2cl::fail(cudaErrorMemoryAllocation, "fake: too large");
    if (m_live_bytes + bytes > m_live_limit) return gc2cl::fail(cudaErrorMemoryAllocation, "fake: out of memory");
    auto* b = new std::vector<unsigned char>(bytes, 0xEE);
    m_live_bytes += bytes;
    m_live.insert(b);
    *out = b;
    return cudaSuccess;
  }
  void release_buffer(gc2cl::BufferHandle buffer) override {
    auto* b = static_cast<std::vector<unsigned char>*>(buffer);
    REQUIRE(m_live.erase(b) == 1);  // never released twice
    m_live_bytes -= b->size();
    delete b;
  }
  cudaError_t write(gc2cl::BufferHandle dst, size_t offset, const void* src, size_t bytes) override {
    std::memcpy(at(dst, offset, bytes), src, bytes);
    return cudaSuccess;
  }
  cudaError_t read(gc2cl::BufferHandle src, size_t offset, void* dst, size_t bytes) override {
    std::memcpy(dst, at(src, offset, bytes), bytes);
    return cudaSuccess;
  }
  cudaError_t copy(gc2cl::BufferHandle src, size_t so, gc2cl::BufferHandle dst, size_t doff,
                   size_t bytes) override {
    std::memcpy(at(dst, doff, bytes), at(src, so, bytes), bytes);
    return cudaSuccess;
  }
  cudaError_t fill(gc2cl::BufferHandle dst, size_t offset, unsigned char value, size_t bytes) override {
    std::memset(at(dst, offset, bytes), value, bytes);
    return cudaSuccess;
  }
  cudaError_t finish_queued(const char*) override {
    ++m_finishes;
    return m_finish_error;
  }
  size_t live() const { return m_live.size(); }
  int m_finishes = 0;                     // finish_queued calls
  cudaError_t m_finish_error = cudaSuccess;  // what finish_queued returns
  size_t m_limit = size_t(1) << 30;       // largest single buffer
  size_t m_live_limit = size_t(1) << 40;  // largest total of live buffers

 private:
  unsigned char* at(gc2cl::BufferHandle b, size_t offset, size_t bytes) {
    auto* v = static_cast<std::vector<unsigned char>*>(b);
    REQUIRE(m_live.count(v) == 1);
    REQUIRE(offset + bytes <= v->size());  // DeviceMemory validated the range already
    return v->data() + offset;
  }
  std::set<std::vector<unsigned char>*> m_live;
  size_t m_live_bytes = 0;
};

struct Fixture {
  FakeBackend backend;
  gc2cl::AddressSpace space{size_t(1) << 28};
  gc2cl::DeviceMemory memory{backend, space};
  Fixture() { gc2cl::reset_error_state(); }
};

}  // namespace

TEST_CASE("malloc, copies with offsets in all directions, memset, free", "[device_memory]") {
  Fixture f;
  void* a = nullptr;
  void* b = nullptr;
  REQUIRE(f.memory.allocate(16 * sizeof(double), &a) == cudaSuccess);
  REQUIRE(f.memory.allocate(16 * sizeof(double), &b) == cudaSuccess);
  CHECK(a != b);
  CHECK(f.space.contains(reinterpret_cast<uintptr_t>(a)));
  double host[16];
  for (int i = 0; i < 16; ++i) host[i] = i;
  // gpu_x + k style offsets
  double* da = static_cast<double*>(a);
  double* db = static_cast<double*>(b);
  REQUIRE(f.memory.copy(da, host, sizeof host, cudaMemcpyHostToDevice) == cudaSuccess);
  REQUIRE(f.memory.copy(db + 4, da + 8, 8 * sizeof(double), cudaMemcpyDeviceToDevice) == cudaSuccess);
  REQUIRE(f.memory.set(db, 0, 4 * sizeof(double)) == cudaSuccess);
  REQUIRE(f.memory.set(db + 12, 0xFF, 4 * sizeof(double)) == cudaSuccess);
  double out[16];
  REQUIRE(f.memory.copy(out, db, sizeof out, cudaMemcpyDeviceToHost) == cudaSuccess);
  for (int i = 0; i < 4; ++i) CHECK(out[i] == 0.0);
  for (int i = 4; i < 12; ++i) CHECK(out[i] == i + 4);
  unsigned char bytes[4 * sizeof(double)];
  std::memcpy(bytes, out + 12, sizeof bytes);
  for (unsigned char c : bytes) CHECK(c == 0xFF);
  // Default infers the direction from the table; HostToHost is a plain copy.
  double one = 0.0;
  REQUIRE(f.memory.copy(&one, da + 3, sizeof one, cudaMemcpyDefault) == cudaSuccess);
  CHECK(one == 3.0);
  double two = 0.0;
  REQUIRE(f.memory.copy(&two, &one, sizeof two, cudaMemcpyHostToHost) == cudaSuccess);
  CHECK(two == 3.0);
  CHECK(f.memory.release(a) == cudaSuccess);
  CHECK(f.memory.release(b) == cudaSuccess);
  CHECK(f.backend.live() == 0);
  CHECK(gc2cl::peek_last_error() == cudaSuccess);
}

TEST_CASE("misuse returns CUDA codes and touches nothing", "[device_memory]") {
  Fixture f;
  void* a = nullptr;
  REQUIRE(f.memory.allocate(64, &a) == cudaSuccess);
  char* da = static_cast<char*>(a);
  char host[128] = {};
  CHECK(f.memory.release(da + 1) == cudaErrorInvalidDevicePointer);  // interior address
  CHECK(std::string(gc2cl::last_error_detail()).find("not the start of an allocation") != std::string::npos);
  CHECK(f.memory.copy(da, host, 65, cudaMemcpyHostToDevice) == cudaErrorInvalidValue);
  CHECK(std::string(gc2cl::last_error_detail()).find("runs past the end of its allocation (offset 0 of 64 bytes)") !=
        std::string::npos);
  CHECK(f.memory.copy(host, da + 60, 8, cudaMemcpyDeviceToHost) == cudaErrorInvalidValue);
  CHECK(f.memory.copy(da + 64, host, 1, cudaMemcpyHostToDevice) == cudaErrorInvalidDevicePointer);
  CHECK(f.memory.copy(host, host + 8, 8, cudaMemcpyDeviceToHost) == cudaErrorInvalidDevicePointer);
  CHECK(f.memory.copy(da, da + 8, 16, cudaMemcpyDeviceToDevice) == cudaErrorInvalidValue);  // overlap
  CHECK(f.memory.copy(da, host, 8, static_cast<cudaMemcpyKind>(7)) == cudaErrorInvalidMemcpyDirection);
  // A device address passed where host memory is expected must not be dereferenced.
  CHECK(f.memory.copy(da, da, 8, cudaMemcpyHostToDevice) == cudaErrorInvalidValue);
  CHECK(f.memory.copy(host, da, 8, cudaMemcpyHostToHost) == cudaErrorInvalidValue);
  CHECK(f.memory.copy(nullptr, da, 8, cudaMemcpyDeviceToHost) == cudaErrorInvalidValue);
  CHECK(f.memory.set(da + 32, 0, 33) == cudaErrorInvalidValue);
  CHECK(f.memory.set(host, 0, 1) == cudaErrorInvalidDevicePointer);
  CHECK(gc2cl::take_last_error() == cudaErrorInvalidDevicePointer);
  CHECK(gc2cl::take_last_error() == cudaSuccess);
  CHECK(f.memory.release(a) == cudaSuccess);
  CHECK(f.memory.release(a) == cudaErrorInvalidDevicePointer);  // double free
  CHECK(std::string(gc2cl::last_error_detail()).find("unknown or already freed") != std::string::npos);
  CHECK(f.memory.release(host) == cudaErrorInvalidDevicePointer);  // never a device pointer
  CHECK(f.memory.copy(host, da, 8, cudaMemcpyDeviceToHost) == cudaErrorInvalidDevicePointer);  // freed
  CHECK(f.memory.release(nullptr) == cudaSuccess);
  CHECK(f.memory.allocate(8, nullptr) == cudaErrorInvalidValue);
  f.backend.m_limit = 16;
  void* big = reinterpret_cast<void*>(1);
  CHECK(f.memory.allocate(17, &big) == cudaErrorMemoryAllocation);
  CHECK(big == nullptr);
  CHECK(f.memory.table().size() == 0);
  CHECK(f.memory.allocate(size_t(1) << 29, &big) == cudaErrorMemoryAllocation);  // beyond the range
  CHECK(f.backend.live() == 0);
}

TEST_CASE("zero-byte allocations and copies", "[device_memory]") {
  Fixture f;
  void* z = nullptr;
  REQUIRE(f.memory.allocate(0, &z) == cudaSuccess);
  CHECK(z != nullptr);
  char host[4];
  CHECK(f.memory.copy(z, host, 0, cudaMemcpyHostToDevice) == cudaSuccess);
  CHECK(f.memory.copy(z, host, 1, cudaMemcpyHostToDevice) == cudaErrorInvalidValue);
  // 0 bytes: success whatever the pointers (an empty or not yet allocated emxArray), as in CUDA.
  CHECK(f.memory.copy(nullptr, nullptr, 0, cudaMemcpyDeviceToDevice) == cudaSuccess);
  CHECK(f.memory.copy(z, nullptr, 0, cudaMemcpyHostToDevice) == cudaSuccess);
  CHECK(f.memory.copy(nullptr, z, 0, cudaMemcpyDeviceToHost) == cudaSuccess);
  CHECK(f.memory.set(nullptr, 0, 0) == cudaSuccess);
  CHECK(f.memory.copy(host, host, 0, static_cast<cudaMemcpyKind>(9)) == cudaErrorInvalidMemcpyDirection);
  CHECK(gc2cl::take_last_error() == cudaErrorInvalidMemcpyDirection);
  CHECK(gc2cl::take_last_error() == cudaSuccess);
  CHECK(f.memory.release(z) == cudaSuccess);
  CHECK(f.backend.live() == 0);
}

TEST_CASE("cudaFree waits for the queued work, and still frees when that work failed", "[device_memory]") {
  Fixture f;
  void* a = nullptr;
  void* b = nullptr;
  REQUIRE(f.memory.allocate(64, &a) == cudaSuccess);
  REQUIRE(f.memory.allocate(64, &b) == cudaSuccess);
  CHECK(f.backend.m_finishes == 0);
  CHECK(f.memory.release(a) == cudaSuccess);
  CHECK(f.backend.m_finishes == 1);
  // Null and unknown pointers free nothing, so they wait for nothing.
  CHECK(f.memory.release(nullptr) == cudaSuccess);
  CHECK(f.memory.release(a) == cudaErrorInvalidDevicePointer);
  CHECK(f.backend.m_finishes == 1);
  // An earlier command's failure is cudaFree's result; the allocation is gone all the same.
  f.backend.m_finish_error = cudaErrorLaunchFailure;
  CHECK(f.memory.release(b) == cudaErrorLaunchFailure);
  CHECK(f.backend.m_finishes == 2);
  f.backend.m_finish_error = cudaSuccess;
  CHECK(f.memory.release(b) == cudaErrorInvalidDevicePointer);
}

TEST_CASE("named symbols", "[device_memory]") {
  Fixture f;
  const float table[4] = {1, 2, 3, 4};
  REQUIRE(f.memory.copy_to_symbol("coeffs", table, sizeof table, 0, cudaMemcpyHostToDevice) == cudaSuccess);
  void* p = f.memory.symbol_address("coeffs", sizeof table);
  REQUIRE(p != nullptr);
  CHECK(f.memory.symbol_address("coeffs", 0) == p);
  CHECK(f.memory.symbol_address("coeffs", sizeof table + 1) == nullptr);
  const float two[2] = {7, 8};
  REQUIRE(f.memory.copy_to_symbol("coeffs", two, sizeof two, 2 * sizeof(float), cudaMemcpyHostToDevice) ==
          cudaSuccess);
  float out[4] = {};
  REQUIRE(f.memory.copy_from_symbol(out, "coeffs", sizeof out, 0, cudaMemcpyDeviceToHost) == cudaSuccess);
  CHECK(out[0] == 1);
  CHECK(out[1] == 2);
  CHECK(out[2] == 7);
  CHECK(out[3] == 8);
  CHECK(f.memory.copy_to_symbol("coeffs", two, sizeof two, 3 * sizeof(float), cudaMemcpyHostToDevice) ==
        cudaErrorInvalidValue);
  CHECK(f.memory.copy_from_symbol(out, "missing", 4, 0, cudaMemcpyDeviceToHost) == cudaErrorInvalidSymbol);
  CHECK(f.memory.copy_to_symbol("coeffs", two, 4, 0, cudaMemcpyDeviceToHost) == cudaErrorInvalidMemcpyDirection);
  // Created zero-filled when first named with a size.
  float* zeros = static_cast<float*>(f.memory.symbol_address("zeros", 8));
  REQUIRE(zeros != nullptr);
  REQUIRE(f.memory.copy(out, zeros, 8, cudaMemcpyDeviceToHost) == cudaSuccess);
  CHECK(out[0] == 0.0f);
  CHECK(out[1] == 0.0f);
  f.memory.release_all();
  CHECK(f.backend.live() == 0);
  CHECK(f.memory.symbol_address("coeffs", 0) != p);  // recreated fresh after a reset
}

TEST_CASE("freed buffers are reused by the next allocation of the same size", "[device_memory][pool]") {
  FakeBackend backend;
  gc2cl::AddressSpace space{size_t(1) << 28};
  gc2cl::DeviceMemory memory{backend, space, 1000};
  gc2cl::reset_error_state();
  void* a = nullptr;
  REQUIRE(memory.allocate(400, &a) == cudaSuccess);
  const double value = 42.0;
  REQUIRE(memory.copy(a, &value, sizeof value, cudaMemcpyHostToDevice) == cudaSuccess);
  REQUIRE(memory.release(a) == cudaSuccess);
  CHECK(backend.live() == 1);  // kept idle
  CHECK(memory.idle().bytes() == 400);
  double back = 0.0;
  CHECK(memory.copy(&back, a, sizeof back, cudaMemcpyDeviceToHost) == cudaErrorInvalidDevicePointer);

  void* b = nullptr;
  REQUIRE(memory.allocate(400, &b) == cudaSuccess);
  CHECK(b != a);                   // a fresh device address: stale pointers stay invalid
  CHECK(backend.live() == 1);      // but the same buffer underneath
  CHECK(memory.idle().count() == 0);
  void* c = nullptr;
  REQUIRE(memory.allocate(300, &c) == cudaSuccess);  // another size: a new buffer
  CHECK(backend.live() == 2);

  // The capacity bounds what stays idle: least recently freed goes first.
  void* d = nullptr;
  REQUIRE(memory.allocate(500, &d) == cudaSuccess);
  REQUIRE(memory.release(b) == cudaSuccess);  // idle 400
  REQUIRE(memory.release(c) == cudaSuccess);  // idle 700
  REQUIRE(memory.release(d) == cudaSuccess);  // 1200 > 1000: the 400 one is released
  CHECK(memory.idle().bytes() == 800);
  CHECK(backend.live() == 2);
  void* big = nullptr;
  REQUIRE(memory.allocate(2000, &big) == cudaSuccess);
  REQUIRE(memory.release(big) == cudaSuccess);  // larger than the capacity: released at once
  CHECK(backend.live() == 2);

  memory.release_all();  // cudaDeviceReset frees idle buffers too
  CHECK(backend.live() == 0);
  CHECK(memory.idle().count() == 0);
}

TEST_CASE("idle buffers never make an allocation fail", "[device_memory][pool]") {
  FakeBackend backend;
  gc2cl::AddressSpace space{size_t(1) << 28};
  gc2cl::DeviceMemory memory{backend, space, 1 << 20};
  gc2cl::reset_error_state();
  void* a = nullptr;
  REQUIRE(memory.allocate(600, &a) == cudaSuccess);
  REQUIRE(memory.release(a) == cudaSuccess);
  // The fake refuses anything while its live total would pass 1000 bytes; the idle 600 must go.
  backend.m_live_limit = 1000;
  void* b = nullptr;
  REQUIRE(memory.allocate(700, &b) == cudaSuccess);
  CHECK(gc2cl::peek_last_error() == cudaSuccess);  // the first, failed try is not reported
  CHECK(backend.live() == 1);
  CHECK(memory.idle().count() == 0);
  void* c = nullptr;
  CHECK(memory.allocate(700, &c) == cudaErrorMemoryAllocation);  // a real shortage still is
  REQUIRE(memory.release(b) == cudaSuccess);
}
