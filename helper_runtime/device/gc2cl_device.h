// gc2cl_device.h: the OpenCL C 1.2 side of translated GPU Coder kernels — rtwtypes for OpenCL, the
// mw* thread-index helpers with GPU Coder's names and widths, CUDART_* constants, and small helpers
// OpenCL C lacks. The runtime puts this folder on the build's -I path and defines GC2CL_CLUSTERS.
#ifndef GC2CL_DEVICE_H
#define GC2CL_DEVICE_H

/* ---- extensions (each guarded: a target without them can still include this header) ---------- */
#ifdef cl_khr_fp64
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#define GC2CL_HAS_FP64 1
#endif
#ifdef cl_khr_int64_base_atomics
#pragma OPENCL EXTENSION cl_khr_int64_base_atomics : enable
#define GC2CL_HAS_INT64_ATOMICS 1
#endif

/* Number of sub-devices one launch is spread over (see gc2cl_group_id / gc2cl_num_groups below).
   The runtime passes -DGC2CL_CLUSTERS=N when it builds a program; 1 when built elsewhere. */
#ifndef GC2CL_CLUSTERS
#define GC2CL_CLUSTERS 1
#endif

/* ---- rtwtypes ------------------------------------------------------------------------------- */
typedef char int8_T;
typedef uchar uint8_T;
typedef short int16_T;
typedef ushort uint16_T;
typedef int int32_T;
typedef uint uint32_T;
typedef long int64_T;
typedef ulong uint64_T;
typedef float real32_T;
#ifdef GC2CL_HAS_FP64
typedef double real_T;
typedef double real64_T;
typedef double time_T;
#endif
typedef uchar boolean_T; /* bool is not allowed as a kernel parameter type; the host's is 1 byte */
typedef int int_T;
typedef uint uint_T;
typedef ulong ulong_T;
typedef long long_T;
typedef ulong ulonglong_T;
typedef char char_T;
typedef uchar uchar_T;
typedef uchar byte_T;

typedef struct {
  real32_T re;
  real32_T im;
} creal32_T;
#ifdef GC2CL_HAS_FP64
typedef struct {
  real_T re;
  real_T im;
} creal_T;
typedef creal_T creal64_T;
#endif
typedef struct {
  int8_T re;
  int8_T im;
} cint8_T;
typedef struct {
  uint8_T re;
  uint8_T im;
} cuint8_T;
typedef struct {
  int16_T re;
  int16_T im;
} cint16_T;
typedef struct {
  uint16_T re;
  uint16_T im;
} cuint16_T;
typedef struct {
  int32_T re;
  int32_T im;
} cint32_T;
typedef struct {
  uint32_T re;
  uint32_T im;
} cuint32_T;

#ifndef true
#define true 1
#endif
#ifndef false
#define false 0
#endif

#define MAX_int8_T ((int8_T)(127))
#define MIN_int8_T ((int8_T)(-128))
#define MAX_uint8_T ((uint8_T)(255U))
#define MAX_int16_T ((int16_T)(32767))
#define MIN_int16_T ((int16_T)(-32768))
#define MAX_uint16_T ((uint16_T)(65535U))
#define MAX_int32_T ((int32_T)(2147483647))
#define MIN_int32_T ((int32_T)(-2147483647 - 1))
#define MAX_uint32_T ((uint32_T)(0xFFFFFFFFU))
#define MAX_int64_T ((int64_T)(9223372036854775807L))
#define MIN_int64_T ((int64_T)(-9223372036854775807L - 1L))
#define MAX_uint64_T ((uint64_T)(0xFFFFFFFFFFFFFFFFUL))

/* ---- CUDA math constants -------------------------------------------------------------------- */
#define CUDART_NAN_F NAN
#define CUDART_INF_F INFINITY
#ifdef GC2CL_HAS_FP64
#define CUDART_NAN (as_double(0x7FF8000000000000UL))
#define CUDART_INF (as_double(0x7FF0000000000000UL))
#endif

/* ---- cluster-aware group geometry -----------------------------------------------------------
   With GC2CL_CLUSTERS = N > 1 the runtime splits a launch's work-groups along dimension 0 into N
   equal contiguous chunks, each enqueued on its own sub-device with a global offset. get_global_id
   already includes the offset; the group id and group count in dimension 0 must be corrected, which
   these do. Translated code should use them for blockIdx / gridDim (identical when N = 1). */
static inline size_t gc2cl_group_id(uint d) {
  return d == 0U ? get_group_id(0) + get_global_offset(0) / get_local_size(0) : get_group_id(d);
}
static inline size_t gc2cl_num_groups(uint d) {
  return d == 0U ? get_num_groups(0) * (size_t)GC2CL_CLUSTERS : get_num_groups(d);
}
static inline size_t gc2cl_global_size(uint d) { return gc2cl_num_groups(d) * get_local_size(d); }

/* ---- GPU Coder's MWCudaDimUtility helpers --------------------------------------------------- */
/* blockDim.x*y*z */
static inline int mwGetThreadsPerBlock(void) {
  return (int)(get_local_size(0) * get_local_size(1) * get_local_size(2));
}
/* gridDim.x*y*z */
static inline int mwGetBlocksPerGrid(void) {
  return (int)(gc2cl_num_groups(0) * gc2cl_num_groups(1) * gc2cl_num_groups(2));
}
/* threads per block x blocks per grid, 64-bit */
static inline ulong mwGetTotalThreadsLaunched(void) {
  return (ulong)(get_local_size(0) * get_local_size(1) * get_local_size(2)) *
         ((ulong)gc2cl_num_groups(0) * (ulong)gc2cl_num_groups(1) * (ulong)gc2cl_num_groups(2));
}
/* linear block index, x fastest */
static inline ulong gc2cl_linear_block_index(void) {
  return (ulong)gc2cl_group_id(0) +
         (ulong)gc2cl_num_groups(0) *
             ((ulong)gc2cl_group_id(1) + (ulong)gc2cl_num_groups(1) * (ulong)gc2cl_group_id(2));
}
static inline int mwGetBlockIndex(void) { return (int)gc2cl_linear_block_index(); }
/* linear thread index within the block, x fastest */
static inline int mwGetThreadIndexWithinBlock(void) {
  return (int)(get_local_id(0) +
               get_local_size(0) * (get_local_id(1) + get_local_size(1) * get_local_id(2)));
}
/* linear block index x threads per block + thread index within the block, 64-bit */
static inline ulong mwGetGlobalThreadIndex(void) {
  return gc2cl_linear_block_index() * (ulong)(get_local_size(0) * get_local_size(1) * get_local_size(2)) +
         (ulong)mwGetThreadIndexWithinBlock();
}
static inline int mwGetGlobalThreadIndexInXDimension(void) { return (int)get_global_id(0); }
static inline int mwGetGlobalThreadIndexInYDimension(void) { return (int)get_global_id(1); }
static inline int mwGetGlobalThreadIndexInZDimension(void) { return (int)get_global_id(2); }
/* true for the block whose indices are the last in all three dimensions */
static inline int mwIsLastBlock(void) {
  return gc2cl_group_id(0) == gc2cl_num_groups(0) - 1 && gc2cl_group_id(1) == gc2cl_num_groups(1) - 1 &&
         gc2cl_group_id(2) == gc2cl_num_groups(2) - 1;
}

/* ---- CUDA bit casts and bit counts used by generated atomic/reduction helpers --------------- */
static inline uint __float_as_uint(float x) { return as_uint(x); }
static inline float __uint_as_float(uint x) { return as_float(x); }
static inline int __float_as_int(float x) { return as_int(x); }
static inline float __int_as_float(int x) { return as_float(x); }
static inline int __popc(uint x) { return (int)popcount(x); }
static inline int __popcll(ulong x) { return (int)popcount(x); }
#ifdef GC2CL_HAS_FP64
static inline long __double_as_longlong(double x) { return as_long(x); }
static inline double __longlong_as_double(long x) { return as_double(x); }
#endif

/* ---- atomics OpenCL C 1.2 lacks ------------------------------------------------------------- */
/* float atomic add as a compare-and-swap loop over the bit pattern; returns the old value */
static inline float gc2cl_atomic_add_f32(volatile __global float* address, float value) {
  volatile __global uint* word = (volatile __global uint*)address;
  uint old = *word;
  uint assumed;
  do {
    assumed = old;
    old = atomic_cmpxchg(word, assumed, as_uint(as_float(assumed) + value));
  } while (assumed != old);
  return as_float(old);
}
#ifdef GC2CL_HAS_INT64_ATOMICS
/* MWAtomicUtility's 64-bit unsigned atomic add; returns the old value */
static inline ulong gpu_uint64_atomicAdd(volatile __global ulong* address, ulong value) {
  return atom_add(address, value);
}
#ifdef GC2CL_HAS_FP64
static inline double gc2cl_atomic_add_f64(volatile __global double* address, double value) {
  volatile __global ulong* word = (volatile __global ulong*)address;
  ulong old = *word;
  ulong assumed;
  do {
    assumed = old;
    old = atom_cmpxchg(word, assumed, as_ulong(as_double(assumed) + value));
  } while (assumed != old);
  return as_double(old);
}
#endif
#endif

#endif /* GC2CL_DEVICE_H */
