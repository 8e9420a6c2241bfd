//
// File: main.h
//
#ifndef MAIN_H
#define MAIN_H

// Include Files
#include "rtwtypes.h"

#endif
