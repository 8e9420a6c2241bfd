//
// File: rt_defines.h
//
// GPU Coder version                    : 21.1
//
#ifndef RT_DEFINES_H
#define RT_DEFINES_H

#define RT_PI                          3.14159265358979323846
#define RT_PIF                         3.1415927F
#define RT_LN_10                       2.30258509299404568402
#define RT_HALF_PI                     (RT_PI / 2.0)

#endif
