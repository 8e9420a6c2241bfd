//
// File: rtwtypes.h
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

#ifndef RTWTYPES_H
#define RTWTYPES_H

//=======================================================================*
// Target hardware information
//   Device type: Generic->MATLAB Host Computer
//   Number of bits:     char:   8    short:   16    int:  32
//                       long:  64    long long:  64
//                       native word size:  64
//   Byte ordering: LittleEndian
//   Signed integer division rounds to: Zero
//   Shift right on a signed integer as arithmetic shift: on
//=======================================================================

//=======================================================================*
// Fixed width word size data types:                                     *
//   int8_T, int16_T, int32_T     - signed 8, 16, or 32 bit integers     *
//   uint8_T, uint16_T, uint32_T  - unsigned 8, 16, or 32 bit integers   *
//   real32_T, real64_T           - 32 and 64 bit floating point numbers *
//=======================================================================
typedef signed char int8_T;
typedef unsigned char uint8_T;
typedef short int16_T;
typedef unsigned short uint16_T;
typedef int int32_T;
typedef unsigned int uint32_T;
typedef long int64_T;
typedef unsigned long uint64_T;
typedef float real32_T;
typedef double real64_T;

//===========================================================================*
// Generic type definitions: boolean_T, char_T, byte_T, int_T, uint_T,       *
//                           real_T, time_T, ulong_T.                        *
//===========================================================================
typedef double real_T;
typedef double time_T;
typedef bool boolean_T;
typedef int int_T;
typedef unsigned int uint_T;
typedef unsigned long ulong_T;
typedef char char_T;
typedef unsigned char uchar_T;
typedef char_T byte_T;

//===========================================================================*
// Complex number type definitions                                           *
//===========================================================================
#define CREAL_T

typedef struct {
  real32_T re;
  real32_T im;
} creal32_T;

typedef struct {
  real64_T re;
  real64_T im;
} creal64_T;

typedef struct {
  real_T re;
  real_T im;
} creal_T;

//=======================================================================*
// Min and Max:                                                          *
//   int8_T, int16_T, int32_T     - signed 8, 16, or 32 bit integers     *
//   uint8_T, uint16_T, uint32_T  - unsigned 8, 16, or 32 bit integers   *
//=======================================================================
#define MAX_int8_T                     ((int8_T)(127))
#define MIN_int8_T                     ((int8_T)(-128))
#define MAX_uint8_T                    ((uint8_T)(255))
#define MAX_int16_T                    ((int16_T)(32767))
#define MIN_int16_T                    ((int16_T)(-32768))
#define MAX_uint16_T                   ((uint16_T)(65535))
#define MAX_int32_T                    ((int32_T)(2147483647))
#define MIN_int32_T                    ((int32_T)(-2147483647-1))
#define MAX_uint32_T                   ((uint32_T)(0xFFFFFFFFU))
#define MAX_int64_T                    ((int64_T)(9223372036854775807L))
#define MIN_int64_T                    ((int64_T)(-9223372036854775807L-1L))
#define MAX_uint64_T                   ((uint64_T)(0xFFFFFFFFFFFFFFFFUL))

// Logical type definitions
#if (!defined(__cplusplus))
#ifndef false
#define false                          (0U)
#endif

#ifndef true
#define true                           (1U)
#endif
#endif
#endif

//
// File trailer for rtwtypes.h
//
// [EOF]
//
