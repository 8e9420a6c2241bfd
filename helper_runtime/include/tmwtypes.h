/* tmwtypes.h (gc2cl host emulation): MATLAB's fixed-width type names, which many exports'
   rtwtypes.h takes from MATLAB's own tmwtypes.h instead of defining them. Written from the type
   names MathWorks documents (int8_T ... uint64_T, real32_T, real_T, boolean_T, char_T, the
   complex structs, the MAX_/MIN_ limits); only what generated code and rtwtypes.h use. */
#ifndef GC2CL_TMWTYPES_H
#define GC2CL_TMWTYPES_H
#ifndef __TMWTYPES__
#define __TMWTYPES__
#endif

#include <stddef.h>
#include <stdint.h>

typedef int8_t int8_T;
typedef uint8_t uint8_T;
typedef int16_t int16_T;
typedef uint16_t uint16_T;
typedef int32_t int32_T;
typedef uint32_t uint32_T;
typedef int64_t int64_T;
typedef uint64_t uint64_T;
typedef float real32_T;
typedef double real64_T;
typedef double real_T;
typedef double time_T;
#ifdef __cplusplus
typedef bool boolean_T;
#else
typedef unsigned char boolean_T;
#endif
typedef int int_T;
typedef unsigned int uint_T;
typedef unsigned long ulong_T;
typedef long long longlong_T;
typedef unsigned long long ulonglong_T;
typedef char char_T;
typedef unsigned char uchar_T;
typedef char_T byte_T;
#ifdef __cplusplus
typedef char16_t CHAR16_T;
#else
typedef uint16_t CHAR16_T;
#endif
typedef boolean_T mxLogical;
typedef CHAR16_T mxChar;

#define TMW_CPLX_STRUCT(NAME, T) \
  typedef struct {               \
    T re;                        \
    T im;                        \
  } NAME
#ifndef CREAL_T
#define CREAL_T
TMW_CPLX_STRUCT(creal32_T, real32_T);
TMW_CPLX_STRUCT(creal64_T, real64_T);
TMW_CPLX_STRUCT(creal_T, real_T);
#endif
#ifndef CINT8_T
#define CINT8_T
TMW_CPLX_STRUCT(cint8_T, int8_T);
#endif
#ifndef CUINT8_T
#define CUINT8_T
TMW_CPLX_STRUCT(cuint8_T, uint8_T);
#endif
#ifndef CINT16_T
#define CINT16_T
TMW_CPLX_STRUCT(cint16_T, int16_T);
#endif
#ifndef CUINT16_T
#define CUINT16_T
TMW_CPLX_STRUCT(cuint16_T, uint16_T);
#endif
#ifndef CINT32_T
#define CINT32_T
TMW_CPLX_STRUCT(cint32_T, int32_T);
#endif
#ifndef CUINT32_T
#define CUINT32_T
TMW_CPLX_STRUCT(cuint32_T, uint32_T);
#endif
#ifndef CINT64_T
#define CINT64_T
TMW_CPLX_STRUCT(cint64_T, int64_T);
#endif
#ifndef CUINT64_T
#define CUINT64_T
TMW_CPLX_STRUCT(cuint64_T, uint64_T);
#endif
#undef TMW_CPLX_STRUCT

#define MAX_int8_T ((int8_T)(127))
#define MIN_int8_T ((int8_T)(-128))
#define MAX_uint8_T ((uint8_T)(255U))
#define MIN_uint8_T ((uint8_T)(0U))
#define MAX_int16_T ((int16_T)(32767))
#define MIN_int16_T ((int16_T)(-32768))
#define MAX_uint16_T ((uint16_T)(65535U))
#define MIN_uint16_T ((uint16_T)(0U))
#define MAX_int32_T ((int32_T)(2147483647))
#define MIN_int32_T ((int32_T)(-2147483647 - 1))
#define MAX_uint32_T ((uint32_T)(0xFFFFFFFFU))
#define MIN_uint32_T ((uint32_T)(0U))
/* MATLAB's tmwtypes.h defines the 64-bit limits too; an rtwtypes.h may define them again. */
#ifndef MAX_int64_T
#define MAX_int64_T ((int64_T)(9223372036854775807LL))
#endif
#ifndef MIN_int64_T
#define MIN_int64_T ((int64_T)(-9223372036854775807LL - 1LL))
#endif
#ifndef MAX_uint64_T
#define MAX_uint64_T ((uint64_T)(0xFFFFFFFFFFFFFFFFULL))
#endif
#ifndef MIN_uint64_T
#define MIN_uint64_T ((uint64_T)(0ULL))
#endif

#endif /* GC2CL_TMWTYPES_H */
