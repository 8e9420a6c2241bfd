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

/* ---- CUDA math constants (math_constants.h; the host has helper_runtime/include's copy) ------- */
#define CUDART_NAN_F NAN
#define CUDART_INF_F INFINITY
#define CUDART_MIN_DENORM_F (as_float(0x00000001U))
#define CUDART_MAX_NORMAL_F FLT_MAX
#define CUDART_NEG_ZERO_F (-0.0f)
#define CUDART_ZERO_F 0.0f
#define CUDART_ONE_F 1.0f
#define CUDART_SQRT_HALF_F 0.707106781f
#define CUDART_SQRT_TWO_F 1.414213562f
#define CUDART_PI_F 3.141592654f
#define CUDART_PIO2_F 1.570796327f
#define CUDART_PIO4_F 0.785398163f
#define CUDART_LN2_F 0.693147181f
#ifdef GC2CL_HAS_FP64
#define CUDART_NAN (as_double(0x7FF8000000000000UL))
#define CUDART_INF (as_double(0x7FF0000000000000UL))
#define CUDART_MIN_DENORM (as_double(0x0000000000000001UL))
#define CUDART_NEG_ZERO (-0.0)
#define CUDART_ZERO 0.0
#define CUDART_ONE 1.0
#define CUDART_SQRT_TWO 1.4142135623730951e+0
#define CUDART_SQRT_HALF 7.0710678118654757e-1
#define CUDART_PI 3.1415926535897931e+0
#define CUDART_PIO2 1.5707963267948966e+0
#define CUDART_PIO4 7.8539816339744828e-1
#define CUDART_LN2 6.9314718055994529e-1
#endif

/* ---- cluster-aware group geometry -----------------------------------------------------------
   With GC2CL_CLUSTERS = N > 1 the runtime enqueues a launch of G work-groups (dimension 0) as up to
   N chunks, chunk i on sub-device i running the launch's work-groups i, i + N, i + 2N, ... below G:
   GPU Coder numbers threads along the problem's loop nest and the costly iterations are seldom
   spread evenly over it, so interleaving shares them out. CUDA blocks are independent, so any
   assignment of blocks to sub-devices keeps a kernel's meaning. Chunk i's global offset is
   (i + N * G) * local size, from which these recover the launch's own geometry (no padding: gridDim
   and mwIsLastBlock see G). Translated code uses them for blockIdx / gridDim and the global index
   (identical to the OpenCL built-ins when N = 1). */
#if GC2CL_CLUSTERS > 1
static inline size_t gc2cl_chunk_code(void) { return get_global_offset(0) / get_local_size(0); }
#endif
/* Which chunk (sub-device) runs this work-item; 0 without clusters. */
static inline size_t gc2cl_chunk_index(void) {
#if GC2CL_CLUSTERS > 1
  return gc2cl_chunk_code() % (size_t)GC2CL_CLUSTERS;
#else
  return 0;
#endif
}
static inline size_t gc2cl_group_id(uint d) {
#if GC2CL_CLUSTERS > 1
  if (d == 0U) return get_group_id(0) * (size_t)GC2CL_CLUSTERS + gc2cl_chunk_index();
#endif
  return get_group_id(d);
}
static inline size_t gc2cl_num_groups(uint d) {
#if GC2CL_CLUSTERS > 1
  if (d == 0U) return gc2cl_chunk_code() / (size_t)GC2CL_CLUSTERS;
#endif
  return get_num_groups(d);
}
static inline size_t gc2cl_global_size(uint d) { return gc2cl_num_groups(d) * get_local_size(d); }
/* blockIdx * blockDim + threadIdx */
static inline size_t gc2cl_global_id(uint d) {
#if GC2CL_CLUSTERS > 1
  if (d == 0U) return gc2cl_group_id(0) * get_local_size(0) + get_local_id(0);
#endif
  return get_global_id(d);
}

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
static inline int mwGetGlobalThreadIndexInXDimension(void) { return (int)gc2cl_global_id(0); }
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

/* ---- warp votes ------------------------------------------------------------------------------
   CUDA's warps are 32 consecutive linear thread ids of a block; a partial last warp has fewer
   lanes. __ballot_sync(member_mask, predicate): bit j set when lane j of the caller's warp voted
   true. Through __local votes (gc2cl_votes, one per work-item, declared by the kernel), so every
   work-item of the group must call it: its barriers need the whole group.
   GC2CL_LOCAL_HELPER (always_inline) on every helper that takes a kernel's __local array: a
   `static inline` one that clang leaves out of line, called only with that one array, gets the
   array's address propagated into its body, and PoCL 3.1 then keeps the array as one static
   variable of the kernel's binary, shared by all its worker threads, instead of giving each
   work-group its own (seen: prims_kernel1.gc2cl_votes in the .so's .bss; votes and shuffles of
   concurrent work-groups mixed, about 1 run in 15 under load). Inlined first, the array is used by
   the kernel itself, which PoCL allocates per work-group. */
#define GC2CL_LOCAL_HELPER static inline __attribute__((always_inline))
GC2CL_LOCAL_HELPER uint gc2cl_ballot(uint member_mask, int predicate, __local uint* votes) {
  const uint lid = (uint)(get_local_id(0) +
                          get_local_size(0) * (get_local_id(1) + get_local_size(1) * get_local_id(2)));
  const uint size = (uint)(get_local_size(0) * get_local_size(1) * get_local_size(2));
  const uint base = lid & ~31U;
  uint bits = 0U;
  barrier(CLK_LOCAL_MEM_FENCE); /* the previous vote has been read */
  votes[lid] = predicate ? 1U : 0U;
  barrier(CLK_LOCAL_MEM_FENCE);
  for (uint j = 0U; j < 32U && base + j < size; ++j) bits |= votes[base + j] << j;
  return bits & member_mask;
}

/* The lanes of the caller's warp that exist (a partial last warp has fewer): __activemask() where
   every lane takes the same path, which the translation requires of every warp primitive. */
static inline uint gc2cl_activemask(void) {
  const uint lid = (uint)mwGetThreadIndexWithinBlock();
  const uint left = (uint)mwGetThreadsPerBlock() - (lid & ~31U);
  return left >= 32U ? 0xFFFFFFFFU : ((1U << left) - 1U);
}
GC2CL_LOCAL_HELPER int gc2cl_any(uint member_mask, int predicate, __local uint* votes) {
  return gc2cl_ballot(member_mask, predicate, votes) != 0U;
}
GC2CL_LOCAL_HELPER int gc2cl_all(uint member_mask, int predicate, __local uint* votes) {
  return gc2cl_ballot(member_mask, predicate, votes) == (member_mask & gc2cl_activemask());
}
/* __shfl_sync / __shfl_up_sync / __shfl_down_sync / __shfl_xor_sync(mask, v, arg, width) through
   __local lanes (gc2cl_lanes, declared by the kernel): the value of the source lane CUDA names,
   within segments of `width` lanes; a source outside the caller's segment (or past the block)
   gives the caller's own value, as CUDA's. Every work-item of the group must call them. */
static inline uint gc2cl_shfl_source(uint mode, uint lane, uint arg, uint width) {
  const uint w = width == 0U || width > 32U ? 32U : width;
  const uint base = lane / w * w;
  switch (mode) {
    case 0U: return base + arg % w;                                  /* __shfl_sync */
    case 1U: return lane - base >= arg ? lane - arg : lane;           /* __shfl_up_sync */
    case 2U: return lane - base + arg < w ? lane + arg : lane;        /* __shfl_down_sync */
    default: return (lane ^ arg) < base + w ? lane ^ arg : lane;      /* __shfl_xor_sync */
  }
}
#define GC2CL_SHFL(T)                                                                             \
  GC2CL_LOCAL_HELPER __attribute__((overloadable)) T gc2cl_shfl_mode(uint mode, T v, uint arg,    \
                                                                    uint width, __local ulong* lanes) { \
    __local T* values = (__local T*)lanes;                                                        \
    const uint lid = (uint)mwGetThreadIndexWithinBlock();                                         \
    const uint src = (lid & ~31U) + gc2cl_shfl_source(mode, lid & 31U, arg, width);               \
    T r;                                                                                          \
    barrier(CLK_LOCAL_MEM_FENCE); /* the previous exchange has been read */                      \
    values[lid] = v;                                                                              \
    barrier(CLK_LOCAL_MEM_FENCE);                                                                 \
    r = src < (uint)mwGetThreadsPerBlock() ? values[src] : v;                                     \
    return r;                                                                                     \
  }
GC2CL_SHFL(int)
GC2CL_SHFL(uint)
GC2CL_SHFL(float)
GC2CL_SHFL(long)
GC2CL_SHFL(ulong)
#ifdef GC2CL_HAS_FP64
GC2CL_SHFL(double)
#endif
#undef GC2CL_SHFL
#define gc2cl_shfl(m, v, a, w, l) gc2cl_shfl_mode(0U, (v), (uint)(a), (uint)(w), (l))
#define gc2cl_shfl_up(m, v, a, w, l) gc2cl_shfl_mode(1U, (v), (uint)(a), (uint)(w), (l))
#define gc2cl_shfl_down(m, v, a, w, l) gc2cl_shfl_mode(2U, (v), (uint)(a), (uint)(w), (l))
#define gc2cl_shfl_xor(m, v, a, w, l) gc2cl_shfl_mode(3U, (v), (uint)(a), (uint)(w), (l))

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

/* CUDA's atomicAdd is one name for every element type; OpenCL C 1.2's atomic_add takes 32-bit
   integers only. One overloaded name (a clang extension; PoCL and kvx-poclcc are clang) lets the
   ruleset map every atomicAdd without knowing the pointer's type, so a float or 64-bit atomicAdd
   builds instead of failing at atomic_add. */
#if defined(__clang__)
#define GC2CL_ATOMIC_OVL __attribute__((overloadable, always_inline))
static inline GC2CL_ATOMIC_OVL int gc2cl_atomicAdd(volatile __global int* p, int v) {
  return atomic_add(p, v);
}
static inline GC2CL_ATOMIC_OVL uint gc2cl_atomicAdd(volatile __global uint* p, uint v) {
  return atomic_add(p, v);
}
static inline GC2CL_ATOMIC_OVL int gc2cl_atomicAdd(volatile __local int* p, int v) {
  return atomic_add(p, v);
}
static inline GC2CL_ATOMIC_OVL uint gc2cl_atomicAdd(volatile __local uint* p, uint v) {
  return atomic_add(p, v);
}
static inline GC2CL_ATOMIC_OVL float gc2cl_atomicAdd(volatile __global float* p, float v) {
  return gc2cl_atomic_add_f32(p, v);
}
static inline GC2CL_ATOMIC_OVL float gc2cl_atomicAdd(volatile __local float* p, float v) {
  volatile __local uint* word = (volatile __local uint*)p;
  uint old = *word;
  uint assumed;
  do {
    assumed = old;
    old = atomic_cmpxchg(word, assumed, as_uint(as_float(assumed) + v));
  } while (assumed != old);
  return as_float(old);
}
#ifdef GC2CL_HAS_INT64_ATOMICS
static inline GC2CL_ATOMIC_OVL ulong gc2cl_atomicAdd(volatile __global ulong* p, ulong v) {
  return atom_add(p, v);
}
static inline GC2CL_ATOMIC_OVL long gc2cl_atomicAdd(volatile __global long* p, long v) {
  return atom_add(p, v);
}
static inline GC2CL_ATOMIC_OVL ulong gc2cl_atomicAdd(volatile __local ulong* p, ulong v) {
  return atom_add(p, v);
}
static inline GC2CL_ATOMIC_OVL long gc2cl_atomicAdd(volatile __local long* p, long v) {
  return atom_add(p, v);
}
#ifdef GC2CL_HAS_FP64
static inline GC2CL_ATOMIC_OVL double gc2cl_atomicAdd(volatile __global double* p, double v) {
  return gc2cl_atomic_add_f64(p, v);
}
#endif
#endif

/* atomicSub/Exch/Min/Max/And/Or/Xor/Inc/Dec under one name each, for every width and address space
   the device has: 32-bit integers (and float atomicExch) in core OpenCL 1.2 on __global and
   __local; 64-bit integers where the device has cl_khr_int64_base_atomics (sub, exch, inc, dec)
   and cl_khr_int64_extended_atomics (min, max, and, or, xor). A width the device lacks has no
   overload, so the kernel fails its OpenCL build and is reported. */
#define GC2CL_ATOMIC_OP(NAME, T, SPACE, BUILTIN) \
  static inline GC2CL_ATOMIC_OVL T NAME(volatile SPACE T* p, T v) { return BUILTIN(p, v); }
#define GC2CL_ATOMIC_32(NAME, BUILTIN)                  \
  GC2CL_ATOMIC_OP(NAME, int, __global, BUILTIN)         \
  GC2CL_ATOMIC_OP(NAME, uint, __global, BUILTIN)        \
  GC2CL_ATOMIC_OP(NAME, int, __local, BUILTIN)          \
  GC2CL_ATOMIC_OP(NAME, uint, __local, BUILTIN)
#define GC2CL_ATOMIC_64(NAME, BUILTIN)                  \
  GC2CL_ATOMIC_OP(NAME, long, __global, BUILTIN)        \
  GC2CL_ATOMIC_OP(NAME, ulong, __global, BUILTIN)       \
  GC2CL_ATOMIC_OP(NAME, long, __local, BUILTIN)         \
  GC2CL_ATOMIC_OP(NAME, ulong, __local, BUILTIN)
GC2CL_ATOMIC_32(gc2cl_atomicSub, atomic_sub)
GC2CL_ATOMIC_32(gc2cl_atomicExch, atomic_xchg)
GC2CL_ATOMIC_OP(gc2cl_atomicExch, float, __global, atomic_xchg)
GC2CL_ATOMIC_OP(gc2cl_atomicExch, float, __local, atomic_xchg)
GC2CL_ATOMIC_32(gc2cl_atomicMin, atomic_min)
GC2CL_ATOMIC_32(gc2cl_atomicMax, atomic_max)
GC2CL_ATOMIC_32(gc2cl_atomicAnd, atomic_and)
GC2CL_ATOMIC_32(gc2cl_atomicOr, atomic_or)
GC2CL_ATOMIC_32(gc2cl_atomicXor, atomic_xor)
#ifdef cl_khr_int64_base_atomics
GC2CL_ATOMIC_64(gc2cl_atomicSub, atom_sub)
GC2CL_ATOMIC_64(gc2cl_atomicExch, atom_xchg)
#endif
#ifdef cl_khr_int64_extended_atomics
#pragma OPENCL EXTENSION cl_khr_int64_extended_atomics : enable
GC2CL_ATOMIC_64(gc2cl_atomicMin, atom_min)
GC2CL_ATOMIC_64(gc2cl_atomicMax, atom_max)
GC2CL_ATOMIC_64(gc2cl_atomicAnd, atom_and)
GC2CL_ATOMIC_64(gc2cl_atomicOr, atom_or)
GC2CL_ATOMIC_64(gc2cl_atomicXor, atom_xor)
#endif
/* CUDA's atomicInc / atomicDec wrap at a limit (OpenCL's atomic_inc / atomic_dec do not):
     inc: *p = (old >= limit) ? 0 : old + 1        dec: *p = (old == 0 || old > limit) ? limit : old - 1
   as compare-and-swap loops; unsigned int only, as in CUDA. */
#define GC2CL_ATOMIC_WRAP(SPACE)                                                              \
  static inline GC2CL_ATOMIC_OVL uint gc2cl_atomicInc(volatile SPACE uint* p, uint limit) {   \
    uint old = *p, assumed;                                                                   \
    do {                                                                                      \
      assumed = old;                                                                          \
      old = atomic_cmpxchg(p, assumed, assumed >= limit ? 0U : assumed + 1U);                 \
    } while (assumed != old);                                                                 \
    return old;                                                                               \
  }                                                                                           \
  static inline GC2CL_ATOMIC_OVL uint gc2cl_atomicDec(volatile SPACE uint* p, uint limit) {   \
    uint old = *p, assumed;                                                                   \
    do {                                                                                      \
      assumed = old;                                                                          \
      old = atomic_cmpxchg(p, assumed, (assumed == 0U || assumed > limit) ? limit : assumed - 1U); \
    } while (assumed != old);                                                                 \
    return old;                                                                               \
  }
GC2CL_ATOMIC_WRAP(__global)
GC2CL_ATOMIC_WRAP(__local)
#undef GC2CL_ATOMIC_WRAP
#undef GC2CL_ATOMIC_64
#undef GC2CL_ATOMIC_32
#undef GC2CL_ATOMIC_OP
#undef GC2CL_ATOMIC_OVL
#else /* without overloading: the 32-bit integer forms only */
#define gc2cl_atomicAdd atomic_add
#define gc2cl_atomicSub atomic_sub
#define gc2cl_atomicExch atomic_xchg
#define gc2cl_atomicMin atomic_min
#define gc2cl_atomicMax atomic_max
#define gc2cl_atomicAnd atomic_and
#define gc2cl_atomicOr atomic_or
#define gc2cl_atomicXor atomic_xor
#endif

/* ---- double atan2/sin/cos: fdlibm 5.3 algorithms (GC2CL_FDLIBM) -----------------------
   PoCL 3.1's double atan2, sin and cos cost several times glibc's on a CPU (atan2 alone took about
   as long as the whole sequential Frenet cycle). These are fdlibm's algorithms, the ones glibc's
   results are compared against: atan2/atan in full, sin/cos with fdlibm's medium argument
   reduction (Cody-Waite, three parts of pi/2) for |x| < 2^19 pi/2 and their kernels; error below
   1 ulp over that range (fdlibm's bound), the builtin beyond it and for inf/NaN. Float calls and
   every other function keep the builtins.
   On by default where the compiler is clang (PoCL, Kalray's kvx-poclcc): the double overloads
   are selected with clang's overloadable attribute, so atan2/sin/cos in translated code
   need no rewriting. -DGC2CL_BUILTIN_MATH (e.g. GC2CL_BUILD_OPTIONS) keeps the builtins. */
#if defined(GC2CL_HAS_FP64) && defined(__clang__) && !defined(GC2CL_BUILTIN_MATH)
#define GC2CL_FDLIBM 1
static inline int gc2cl_hi_word(double x) { return (int)(as_ulong(x) >> 32); }

static double gc2cl_fd_atan(double x)
{
#pragma OPENCL FP_CONTRACT OFF
  const double atanhi[4] = {4.63647609000806093515e-01, 7.85398163397448278999e-01,
                            9.82793723247329054082e-01, 1.57079632679489655800e+00};
  const double atanlo[4] = {2.26987774529616870924e-17, 3.06161699786838301793e-17,
                            1.39033110312309984516e-17, 6.12323399573676603587e-17};
  const int hx = gc2cl_hi_word(x);
  const int ix = hx & 0x7fffffff;
  int id;
  if (ix >= 0x44100000) { /* |x| >= 2^66, or NaN */
    if (isnan(x)) return x + x;
    return hx > 0 ? atanhi[3] + atanlo[3] : -atanhi[3] - atanlo[3];
  }
  if (ix < 0x3fdc0000) {           /* |x| < 0.4375 */
    if (ix < 0x3e400000) return x; /* |x| < 2^-27 */
    id = -1;
  } else {
    x = fabs(x);
    if (ix < 0x3ff30000) {   /* |x| < 1.1875 */
      if (ix < 0x3fe60000) { /* 7/16 <= |x| < 11/16 */
        id = 0;
        x = (2.0 * x - 1.0) / (2.0 + x);
      } else { /* 11/16 <= |x| < 19/16 */
        id = 1;
        x = (x - 1.0) / (x + 1.0);
      }
    } else if (ix < 0x40038000) { /* |x| < 2.4375 */
      id = 2;
      x = (x - 1.5) / (1.0 + 1.5 * x);
    } else { /* 2.4375 <= |x| < 2^66 */
      id = 3;
      x = -1.0 / x;
    }
  }
  const double z = x * x;
  const double w = z * z;
  const double s1 =
      z * (3.33333333333329318027e-01 +
           w * (1.42857142725034663711e-01 +
                w * (9.09088713343650656196e-02 +
                     w * (6.66107313738753120669e-02 +
                          w * (4.97687799461593236017e-02 + w * 1.62858201153657823623e-02)))));
  const double s2 = w * (-1.99999999998764832476e-01 +
                         w * (-1.11111104054623557880e-01 +
                              w * (-7.69187620504482999495e-02 +
                                   w * (-5.83357013379057348645e-02 +
                                        w * -3.65315727442169155270e-02))));
  if (id < 0) return x - x * (s1 + s2);
  const double r = atanhi[id] - ((x * (s1 + s2) - atanlo[id]) - x);
  return hx < 0 ? -r : r;
}

static double gc2cl_fd_atan2(double y, double x)
{
#pragma OPENCL FP_CONTRACT OFF
  const double pi = 3.1415926535897931160e+00;
  const double pi_o_2 = 1.5707963267948965580e+00;
  const double pi_lo = 1.2246467991473531772e-16;
  if (isnan(x) || isnan(y)) return x + y;
  if (x == 1.0) return gc2cl_fd_atan(y);
  const int hx = gc2cl_hi_word(x);
  const int hy = gc2cl_hi_word(y);
  const int ix = hx & 0x7fffffff;
  const int iy = hy & 0x7fffffff;
  const int m = ((hy >> 31) & 1) | ((hx >> 30) & 2); /* 2*sign(x) + sign(y) */
  if (y == 0.0) {
    if (m <= 1) return y;
    return m == 2 ? pi : -pi;
  }
  if (x == 0.0) return hy < 0 ? -pi_o_2 : pi_o_2;
  if (isinf(x) || isinf(y)) return atan2(y, x); /* rare: the builtin */
  const int k = (iy - ix) >> 20;
  double z;
  if (k > 60) {
    z = pi_o_2 + 0.5 * pi_lo;
  } else if (hx < 0 && k < -60) {
    z = 0.0;
  } else {
    z = gc2cl_fd_atan(fabs(y / x));
  }
  switch (m) {
    case 0: return z;
    case 1: return -z;
    case 2: return pi - (z - pi_lo);
    default: return (z - pi_lo) - pi;
  }
}

/* fdlibm __kernel_sin / __kernel_cos on [-pi/4, pi/4], x + y the reduced argument */
static double gc2cl_fd_ksin(double x, double y, int iy)
{
#pragma OPENCL FP_CONTRACT OFF
  if ((gc2cl_hi_word(x) & 0x7fffffff) < 0x3e400000) return x; /* |x| < 2^-27 */
  const double z = x * x;
  const double v = z * x;
  const double r = 8.33333333332248946124e-03 +
                   z * (-1.98412698298579493134e-04 +
                        z * (2.75573137070700676789e-06 +
                             z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)));
  if (iy == 0) return x + v * (-1.66666666666666324348e-01 + z * r);
  return x - ((z * (0.5 * y - v * r) - y) - v * -1.66666666666666324348e-01);
}

static double gc2cl_fd_kcos(double x, double y)
{
#pragma OPENCL FP_CONTRACT OFF
  const int ix = gc2cl_hi_word(x) & 0x7fffffff;
  if (ix < 0x3e400000) return 1.0; /* |x| < 2^-27 */
  const double z = x * x;
  const double r = z * (4.16666666666666019037e-02 +
                        z * (-1.38888888888741095749e-03 +
                             z * (2.48015872894767294178e-05 +
                                  z * (-2.75573143513906633035e-07 +
                                       z * (2.08757232129817482790e-09 +
                                            z * -1.13596475577881948265e-11)))));
  if (ix < 0x3fd33333) return 1.0 - (0.5 * z - (z * r - x * y)); /* |x| < 0.3 */
  const double qx =
      ix > 0x3fe90000 ? 0.28125 : as_double((ulong)(uint)(ix - 0x00200000) << 32);
  const double hz = 0.5 * z - qx;
  const double a = 1.0 - qx;
  return a - (hz - (z * r - x * y));
}

/* fdlibm __ieee754_rem_pio2's medium case: x = n pi/2 + (*y0 + *y1), valid for |x| < 2^19 pi/2 */
static int gc2cl_fd_rem_pio2(double x, double* y0, double* y1)
{
#pragma OPENCL FP_CONTRACT OFF
  const double invpio2 = 6.36619772367581382433e-01;
  const double pio2_1 = 1.57079632673412561417e+00;
  const double pio2_1t = 6.07710050650619224932e-11;
  const double pio2_2 = 6.07710050630396597660e-11;
  const double pio2_2t = 2.02226624879595063154e-21;
  const double pio2_3 = 2.02226624871116645580e-21;
  const double pio2_3t = 8.47842766036889956997e-32;
  const int j = (gc2cl_hi_word(x) & 0x7fffffff) >> 20;
  const double t0 = fabs(x);
  const int n = (int)(t0 * invpio2 + 0.5);
  const double fn = (double)n;
  double r = t0 - fn * pio2_1;
  double w = fn * pio2_1t;
  double a = r - w;
  int i = j - ((gc2cl_hi_word(a) >> 20) & 0x7ff);
  if (i > 16) { /* 2nd iteration: good to 118 bits */
    double t = r;
    w = fn * pio2_2;
    r = t - w;
    w = fn * pio2_2t - ((t - r) - w);
    a = r - w;
    i = j - ((gc2cl_hi_word(a) >> 20) & 0x7ff);
    if (i > 49) { /* 3rd iteration: 151 bits */
      t = r;
      w = fn * pio2_3;
      r = t - w;
      w = fn * pio2_3t - ((t - r) - w);
      a = r - w;
    }
  }
  const double b = (r - a) - w;
  if (x < 0.0) {
    *y0 = -a;
    *y1 = -b;
    return -n;
  }
  *y0 = a;
  *y1 = b;
  return n;
}

static double gc2cl_fd_sin(double x)
{
  const int ix = gc2cl_hi_word(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) return gc2cl_fd_ksin(x, 0.0, 0); /* |x| ~<= pi/4 */
  if (ix >= 0x413921fb) return sin(x);                     /* |x| >= 2^19 pi/2, inf, NaN */
  double y0;
  double y1;
  const int n = gc2cl_fd_rem_pio2(x, &y0, &y1);
  switch (n & 3) {
    case 0: return gc2cl_fd_ksin(y0, y1, 1);
    case 1: return gc2cl_fd_kcos(y0, y1);
    case 2: return -gc2cl_fd_ksin(y0, y1, 1);
    default: return -gc2cl_fd_kcos(y0, y1);
  }
}

static double gc2cl_fd_cos(double x)
{
  const int ix = gc2cl_hi_word(x) & 0x7fffffff;
  if (ix <= 0x3fe921fb) return gc2cl_fd_kcos(x, 0.0);
  if (ix >= 0x413921fb) return cos(x);
  double y0;
  double y1;
  const int n = gc2cl_fd_rem_pio2(x, &y0, &y1);
  switch (n & 3) {
    case 0: return gc2cl_fd_kcos(y0, y1);
    case 1: return -gc2cl_fd_ksin(y0, y1, 1);
    case 2: return -gc2cl_fd_kcos(y0, y1);
    default: return gc2cl_fd_ksin(y0, y1, 1);
  }
}

/* Overloads under the builtin names: double goes to fdlibm, float stays the builtin. */
#define GC2CL_OVL __attribute__((overloadable, always_inline))
static inline GC2CL_OVL double gc2cl_atan2(double y, double x) { return gc2cl_fd_atan2(y, x); }
static inline GC2CL_OVL float gc2cl_atan2(float y, float x) { return atan2(y, x); }
static inline GC2CL_OVL double gc2cl_sin(double x) { return gc2cl_fd_sin(x); }
static inline GC2CL_OVL float gc2cl_sin(float x) { return sin(x); }
static inline GC2CL_OVL double gc2cl_cos(double x) { return gc2cl_fd_cos(x); }
static inline GC2CL_OVL float gc2cl_cos(float x) { return cos(x); }
#undef GC2CL_OVL
#define atan2(y, x) gc2cl_atan2(y, x)
#define sin(x) gc2cl_sin(x)
#define cos(x) gc2cl_cos(x)
#endif

/* GPU Coder's device helper for MATLAB's sign(): -1, 0 or 1 of the argument's type; NaN stays NaN
   (x is returned when it compares neither above nor below nor equal to 0). */
#define GC2CL_SIGN(T)                                                                   \
  static inline __attribute__((overloadable, always_inline)) T mwGpuSign(T x) {         \
    return x > (T)0 ? (T)1 : (x < (T)0 ? (T)-1 : (x == (T)0 ? (T)0 : x));              \
  }
GC2CL_SIGN(float)
GC2CL_SIGN(char)
GC2CL_SIGN(short)
GC2CL_SIGN(int)
GC2CL_SIGN(long)
GC2CL_SIGN(uchar)
GC2CL_SIGN(ushort)
GC2CL_SIGN(uint)
GC2CL_SIGN(ulong)
#ifdef GC2CL_HAS_FP64
GC2CL_SIGN(double)
#endif
#undef GC2CL_SIGN

/* ---- half precision as storage --------------------------------------------------------------
   Without cl_khr_fp16 a kernel cannot hold half values, only half memory: the translation reads
   half buffers with vload_half (exact, a float), computes in float, and rounds each stored or
   assigned value once to half, to nearest even as CUDA's __float2half/__double2half do. */
#define gc2cl_half half /* the element type of half buffers in translated signatures */
#define GC2CL_HALF_OVL __attribute__((overloadable, always_inline))
static inline GC2CL_HALF_OVL float gc2cl_to_half(float x) {
  ushort bits;
  vstore_half_rte(x, 0, (__private half*)&bits);
  return vload_half(0, (__private half*)&bits);
}
#ifdef GC2CL_HAS_FP64
static inline GC2CL_HALF_OVL float gc2cl_to_half(double x) {
  ushort bits;
  vstore_half_rte(x, 0, (__private half*)&bits); /* one rounding from double, as CUDA's */
  return vload_half(0, (__private half*)&bits);
}
#endif
/* integers: exact in float up to 2^24, and beyond 65504 the half is infinite either way */
static inline GC2CL_HALF_OVL float gc2cl_to_half(int x) { return gc2cl_to_half((float)x); }
static inline GC2CL_HALF_OVL float gc2cl_to_half(uint x) { return gc2cl_to_half((float)x); }
static inline GC2CL_HALF_OVL float gc2cl_to_half(long x) { return gc2cl_to_half((float)x); }
static inline GC2CL_HALF_OVL float gc2cl_to_half(ulong x) { return gc2cl_to_half((float)x); }
static inline GC2CL_HALF_OVL float gc2cl_to_half(short x) { return gc2cl_to_half((float)x); }
static inline GC2CL_HALF_OVL float gc2cl_to_half(ushort x) { return gc2cl_to_half((float)x); }
static inline GC2CL_HALF_OVL float gc2cl_to_half(char x) { return gc2cl_to_half((float)x); }
static inline GC2CL_HALF_OVL float gc2cl_to_half(uchar x) { return gc2cl_to_half((float)x); }
#undef GC2CL_HALF_OVL
/* x[i] = v for a __global/__local half buffer: v (float or double) rounded to nearest even */
#define gc2cl_store_half(p, v) vstore_half_rte((v), 0, (p))
/* cuda_fp16.h intrinsics on half values held as floats: one operation, rounded once */
static inline float gc2cl_half_to_float(float h) { return h; }
static inline float gc2cl_hadd(float a, float b) { return gc2cl_to_half(a + b); }
static inline float gc2cl_hsub(float a, float b) { return gc2cl_to_half(a - b); }
static inline float gc2cl_hmul(float a, float b) { return gc2cl_to_half(a * b); }
#ifdef GC2CL_HAS_FP64
/* OpenCL rounds double / and sqrt correctly (float ones may be 2.5 and 3 ulp off) */
static inline float gc2cl_hdiv(float a, float b) { return gc2cl_to_half((double)a / (double)b); }
#else
static inline float gc2cl_hdiv(float a, float b) { return gc2cl_to_half(a / b); }
#endif
static inline float gc2cl_hneg(float a) { return -a; }
static inline float gc2cl_habs(float a) { return fabs(a); }
#ifdef GC2CL_HAS_FP64
static inline float gc2cl_hsqrt(float a) { return gc2cl_to_half(sqrt((double)a)); }
#else
static inline float gc2cl_hsqrt(float a) { return gc2cl_to_half(sqrt(a)); }
#endif
static inline int gc2cl_heq(float a, float b) { return a == b; }
static inline int gc2cl_hne(float a, float b) { return a != b; }
static inline int gc2cl_hlt(float a, float b) { return a < b; }
static inline int gc2cl_hle(float a, float b) { return a <= b; }
static inline int gc2cl_hgt(float a, float b) { return a > b; }
static inline int gc2cl_hge(float a, float b) { return a >= b; }
static inline int gc2cl_hisnan(float a) { return isnan(a); }
static inline int gc2cl_hisinf(float a) { return isinf(a); }
#ifdef GC2CL_HAS_FP64
/* a*b+c of halves is exact in double (22-bit product, exponents within 2^-24..2^16): one rounding */
static inline float gc2cl_hfma(float a, float b, float c) {
  return gc2cl_to_half((double)a * (double)b + (double)c);
}
#else
static inline float gc2cl_hfma(float a, float b, float c) { return gc2cl_to_half(fma(a, b, c)); }
#endif

#endif /* GC2CL_DEVICE_H */
