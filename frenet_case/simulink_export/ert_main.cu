//
// File: ert_main.cu
//
// Code generated for Simulink model 'frenet_model'.
//
// Model version                  : 1.4
// Simulink Coder version         : 25.2 (R2025b) 28-Jul-2025
// C/C++ source code generated on : Fri Dec 25 10:00:00 2026
//
// Target selection: ert.tlc
// Embedded hardware selection: ARM Compatible->ARM 64-bit (LP64)
// Code generation objectives: Unspecified
// Validation result: Not run
//
#include <stdio.h>              // This example main program uses printf/fflush
#include <stdlib.h>
#include <time.h>
#include "frenet_model.h"              // Model header file

//
// Associating rt_OneStep with a real-time clock or interrupt service routine
// is what makes the generated code "real-time".  The function rt_OneStep is
// always associated with the base rate of the model.  Subrates are managed
// by the base rate from inside the generated code.  Enabling/disabling
// interrupts and floating point context switches are target specific.  This
// example code indicates where these should take place relative to executing
// the generated code step function.  Overrun behavior should be tailored to
// your application needs.  This example simply sets an error status in the
// real-time model and returns from rt_OneStep.
//
void rt_OneStep(void);
void rt_OneStep(void)
{
  static boolean_T OverrunFlag{ false };

  // Disable interrupts here

  // Check for overrun
  if (OverrunFlag) {
    rtmSetErrorStatus(frenet_model_M, "Overrun");
    return;
  }

  OverrunFlag = true;

  // Save FPU context here (if necessary)
  // Re-enable timer or interrupt here
  // Set model inputs here

  // Step the model
  frenet_model_step();

  // Get model outputs here

  // Indicate task complete
  OverrunFlag = false;

  // Disable interrupts here
  // Restore FPU context here (if necessary)
  // Enable interrupts here
}

//
// The example main function illustrates what is required by your
// application code to initialize, execute, and terminate the generated code.
// Attaching rt_OneStep to a real-time clock is target specific. This example
// illustrates how you do this relative to initializing the model.  The base
// rate of the model is 0.1 s: the loop below steps it every 100 ms, for as
// many steps as the first argument gives (default 10).
//
int main(int argc, const char *argv[])
{
  int32_T steps{ 10 };
  if (argc > 1) {
    steps = static_cast<int32_T>(atoi(argv[1]));
  }

  // Initialize model
  frenet_model_initialize();

  // A straight road and no obstacle: the inputs a model around this block feeds it.
  frenet_model_U.nD = 40.0;
  frenet_model_U.v0 = 10.0;
  frenet_model_U.V_REF = 10.0;
  frenet_model_U.V_MAX = 20.0;
  frenet_model_U.A_MAX = 4.0;
  frenet_model_U.K_MAX = 1.0;
  frenet_model_U.K_J = 0.1;
  frenet_model_U.K_T = 0.1;
  frenet_model_U.K_D = 1.0;
  frenet_model_U.K_LAT = 1.0;
  frenet_model_U.K_LON = 1.0;
  for (int32_T m{0}; m < 13; m++) {
    frenet_model_U.knots[m] = 10.0 * static_cast<real_T>(m);
  }

  for (int32_T m{0}; m < 12; m++) {
    frenet_model_U.coef[m] = 10.0 * static_cast<real_T>(m);
    frenet_model_U.coef[m + 12] = 1.0;
  }

  for (int32_T o{0}; o < 8; o++) {
    frenet_model_U.obstacles[o] = -1000.0;
    frenet_model_U.obstacles[o + 8] = -1000.0;
  }

  for (int32_T k{0}; (k < steps) && (rtmGetErrorStatus(frenet_model_M) ==
        (nullptr)); k++) {
    struct timespec period{ 0, 100000000L };
    rt_OneStep();
    printf("step %d: winner %g of %d, %g feasible\n", static_cast<int>(k),
           frenet_model_Y.winner, static_cast<int>(frenet_model_Y.cost_size),
           frenet_model_Y.nFeasible);
    fflush(stdout);
    frenet_model_U.s0 = frenet_model_Y.nextState[0];
    frenet_model_U.v0 = frenet_model_Y.nextState[1];
    frenet_model_U.a0 = frenet_model_Y.nextState[2];
    frenet_model_U.d0 = frenet_model_Y.nextState[3];
    frenet_model_U.dd0 = frenet_model_Y.nextState[4];
    frenet_model_U.ddd0 = frenet_model_Y.nextState[5];
    nanosleep(&period, nullptr);
  }

  // Terminate model
  frenet_model_terminate();
  return 0;
}

//
// File trailer for generated code.
//
// [EOF]
//
