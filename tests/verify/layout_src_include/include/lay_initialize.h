//
// File: lay_initialize.h
//
#ifndef LAY_INITIALIZE_H
#define LAY_INITIALIZE_H

// Function Declarations
extern void lay_initialize();

#endif
