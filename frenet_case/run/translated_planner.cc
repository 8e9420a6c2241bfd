// The translated variant: the export's entry point as gc2cl translated it (frenet_planner.h of the
// translated folder), run on the gc2cl helper runtime. Compiled into the frenet_translated library.
#include <cstdlib>
#include <memory>
#include <string>

#include "entry_point_planner.h"
#include "frenet_planner.h"
#include "frenet_planner_terminate.h"

namespace frenet {

std::unique_ptr<Planner> make_translated_planner(std::string& error)
{
  // The translated .cl lives in the translated folder; GC2CL_KERNEL_DIR, when set, still wins.
  setenv("GC2CL_KERNEL_DIR", FRENET_TRANSLATED_KERNEL_DIR, 0);
  return make_entry_point_planner(&frenet_planner, &frenet_planner_terminate);
}

}  // namespace frenet
