//
// File: main.cu
//
// GPU Coder version                    : 24.1
// CUDA/C/C++ source code generated on  : 13-Dec-2026 09:12:40
//

//***********************************************************************
// This automatically generated example CUDA main file shows how to call
// entry-point functions that MATLAB Coder generated. You must customize
// this file for your application. Do not modify this file directly.
// Instead, make a copy of this file, modify it, and integrate it into
// your development environment.
//
// This file initializes entry-point function arguments to a default
// size and value before calling the entry-point functions. It does
// not store or use any values returned from the entry-point functions.
// If necessary, it does pre-allocate memory for returned values.
// You can use this file as a starting point for a main function that
// you can deploy in your application.
//
// After you copy the file, and before you deploy it, you must make the
// following changes:
// * For variable-size function arguments, change the example sizes to
// the sizes that your application requires.
// * Change the example values of function arguments to the values that
// your application requires.
// * If the entry-point functions return values, store these values or
// otherwise use them as required by your application.
//
//***********************************************************************

// Include Files
#include "opencl_helper.h"
#include "main.h"
#include "frenet_planner.h"
#include "frenet_planner_terminate.h"

// Function Declarations
static void argInit_12x8_real_T(real_T result[96]);
static void argInit_13x1_real_T(real_T result[13]);
static void argInit_8x3_real_T(real_T result[24]);
static real_T argInit_real_T();
static void main_frenet_planner();

// Function Definitions
//
// Arguments    : real_T result[96]
// Return Type  : void
//
static void argInit_12x8_real_T(real_T result[96])
{
  // Loop over the array to initialize each element.
  for (int32_T idx0{0}; idx0 < 12; idx0++) {
    for (int32_T idx1{0}; idx1 < 8; idx1++) {
      // Set the value of the array element.
      // Change this value to the value that the application requires.
      result[idx0 + 12 * idx1] = argInit_real_T();
    }
  }
}

//
// Arguments    : real_T result[13]
// Return Type  : void
//
static void argInit_13x1_real_T(real_T result[13])
{
  // Loop over the array to initialize each element.
  for (int32_T idx0{0}; idx0 < 13; idx0++) {
    // Set the value of the array element.
    // Change this value to the value that the application requires.
    result[idx0] = argInit_real_T();
  }
}

//
// Arguments    : real_T result[24]
// Return Type  : void
//
static void argInit_8x3_real_T(real_T result[24])
{
  // Loop over the array to initialize each element.
  for (int32_T idx0{0}; idx0 < 8; idx0++) {
    for (int32_T idx1{0}; idx1 < 3; idx1++) {
      // Set the value of the array element.
      // Change this value to the value that the application requires.
      result[idx0 + 8 * idx1] = argInit_real_T();
    }
  }
}

//
// Arguments    : void
// Return Type  : real_T
//
static real_T argInit_real_T()
{
  return 0.0;
}

//
// Arguments    : void
// Return Type  : void
//
static void main_frenet_planner()
{
  static real_T cost_data[400000];
  static boolean_T feasible_data[400000];
  real_T coef_tmp[96];
  real_T obstacles_tmp[24];
  real_T knots_tmp[13];
  real_T nextState[6];
  real_T nFeasible;
  real_T s0_tmp;
  real_T winner;
  int32_T cost_size;
  int32_T feasible_size;

  // Initialize function 'frenet_planner' input arguments.
  s0_tmp = argInit_real_T();

  // Initialize function input argument 'knots'.
  argInit_13x1_real_T(knots_tmp);

  // Initialize function input argument 'coef'.
  argInit_12x8_real_T(coef_tmp);

  // Initialize function input argument 'obstacles'.
  argInit_8x3_real_T(obstacles_tmp);

  // Call the entry-point 'frenet_planner'.
  frenet_planner(s0_tmp, s0_tmp, s0_tmp, s0_tmp, s0_tmp, s0_tmp, s0_tmp,
                 knots_tmp, coef_tmp, obstacles_tmp, s0_tmp, s0_tmp, s0_tmp,
                 s0_tmp, s0_tmp, s0_tmp, s0_tmp, s0_tmp, s0_tmp, s0_tmp,
                 cost_data, *(int32_T (*)[1])&cost_size, feasible_data,
                 *(int32_T (*)[1])&feasible_size, &winner, &nFeasible, nextState);
}

//
// Arguments    : int32_T argc
//                char **argv
// Return Type  : int32_T
//
int32_T main(int32_T, char **)
{
  // The initialize function is being called automatically from your entry-point function. So, a call to initialize is not included here.
  // Invoke the entry-point functions.
  // You can call entry-point functions multiple times.
  main_frenet_planner();

  // Terminate the application.
  // You do not need to do this more than one time.
  frenet_planner_terminate();
  return 0;
}

//
// File trailer for main.cu
//
// [EOF]
//
