//
// File: lay_terminate.h
//
#ifndef LAY_TERMINATE_H
#define LAY_TERMINATE_H

// Function Declarations
extern void lay_terminate();

#endif
