//
// File: chart_types.h
//
// GPU Coder version                    : 21.1
//
#ifndef chart_types_h_
#define chart_types_h_

// Include Files
#include "rtwtypes.h"

/* Forward Declarations */
#ifndef typedef_chart_Bus_Pose
#define typedef_chart_Bus_Pose

typedef struct chart_Bus_Pose_tag
  chart_Bus_Pose;

#endif                                 /* typedef_chart_Bus_Pose */

#define CHART_NUM_JOINTS               (7)

/* Type Definitions */
#ifndef struct_chart_Bus_Pose_tag
#define struct_chart_Bus_Pose_tag

struct chart_Bus_Pose_tag
{
  real_T Position[CHART_NUM_JOINTS];
  real_T Stamp;
};

#endif                                 /* struct_chart_Bus_Pose_tag */
#endif
