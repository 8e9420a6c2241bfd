//
// File: weigh_terminate.h
//
// GPU Coder version                    : 2.3
//
#ifndef WEIGH_TERMINATE_H
#define WEIGH_TERMINATE_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void weigh_terminate();

#endif
