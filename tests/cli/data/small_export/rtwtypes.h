#ifndef RTWTYPES_H
#define RTWTYPES_H
typedef double real_T;
typedef int int32_T;
#endif
