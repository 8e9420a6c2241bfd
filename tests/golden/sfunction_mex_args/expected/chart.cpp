//
// File: chart.cu
//
// Code generated for Simulink model 'chart' (S-function, GPU Coder 1.0 style)
//

// Include Files
#include "opencl_helper.h"
#include "rtwtypes.h"

// Type Definitions
typedef struct {
  real_T (*c1_gpu_u)[100];
  real_T *c1_gpu_y;
} SFc1_chartInstanceStruct;

typedef struct {
  struct {
    real_T (*gpu_w)[100];
    real_T w[100];
  } f0;
} chartStackData;

// Function Declarations
static real_T c1_sq(real_T x);

static const gc2cl::ProgramRef gc2cl_program{"chart.cl", nullptr};

// Function Definitions
//
// Arguments    : real_T x
// Return Type  : real_T
//
static real_T c1_sq(real_T x)
{
  return x * x;
}

/* gc2cl: kernel c1_eML_blk_kernel_kernel1 moved to chart.cl */

//
// Arguments    : SFc1_chartInstanceStruct *chartInstance
//                chartStackData *SD
// Return Type  : void
//
void c1_chart_step(SFc1_chartInstanceStruct *chartInstance, chartStackData *SD)
{
  real_T host_check;
  host_check = c1_sq(2.0);
  (void)host_check;
  gc2cl::launch(gc2cl_program, "c1_eML_blk_kernel_kernel1", dim3(1U, 1U, 1U), dim3(128U, 1U, 1U),
      {gc2cl::global_arg(*chartInstance->c1_gpu_u), gc2cl::global_arg(chartInstance->c1_gpu_y),
      gc2cl::global_arg(*SD->f0.gpu_w)});
}
