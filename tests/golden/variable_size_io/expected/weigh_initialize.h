//
// File: weigh_initialize.h
//
// GPU Coder version                    : 2.3
//
#ifndef WEIGH_INITIALIZE_H
#define WEIGH_INITIALIZE_H

// Include Files
#include "rtwtypes.h"

// Function Declarations
extern void weigh_initialize();

#endif
