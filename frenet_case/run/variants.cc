#include "variants.h"

#include "entry_point_planner.h"
#include "frenet_baseline.h"
#include "handwritten_planner.h"

// Linked with a gc2cl translation (not the CUDA export's emulation): the runtime is there.
#if __has_include("opencl_helper.h")
#include "opencl_helper.h"
#define FRENET_HAVE_GC2CL_RUNTIME 1
#endif

namespace frenet {

#if FRENET_HAVE_TRANSLATED
// Defined in translated_planner.cc, compiled into the frenet_translated library.
std::unique_ptr<Planner> make_translated_planner(std::string& error);
#endif
#if FRENET_HAVE_SIMULINK
// Defined in simulink_planner.cc, compiled into the frenet_translated_simulink library.
std::unique_ptr<Planner> make_simulink_planner(std::string& error);
#endif

std::unique_ptr<Planner> make_variant(const std::string& name, std::string& error,
                                      bool& unavailable)
{
  unavailable = false;
  if (name == "baseline") return make_entry_point_planner(&frenet_baseline);
  if (name == "handwritten") {
#ifdef FRENET_HAVE_GC2CL_RUNTIME
    // The hand port runs with the PoCL settings the runtime gives translated code (its CPU
    // workers pinned, unless GC2CL_PIN_WORKERS=0), so the comparison is of the code, not of
    // where Linux puts PoCL's threads.
    gc2cl::prepare_pocl_workers();
#endif
    auto planner = make_handwritten_planner(error);
    unavailable = planner == nullptr && error.rfind("no OpenCL", 0) == 0;
    return planner;
  }
  if (name == "translated") {
#if FRENET_HAVE_TRANSLATED
    auto planner = make_translated_planner(error);
    unavailable = planner == nullptr && error.rfind("no OpenCL", 0) == 0;
    return planner;
#else
    error = "translated variant not built";
    unavailable = true;
    return nullptr;
#endif
  }
  if (name == "simulink") {
#if FRENET_HAVE_SIMULINK
    auto planner = make_simulink_planner(error);
    unavailable = planner == nullptr && error.rfind("no OpenCL", 0) == 0;
    return planner;
#else
    error = "simulink variant not built";
    unavailable = true;
    return nullptr;
#endif
  }
  error = "unknown variant '" + name + "' (baseline, translated, handwritten, simulink)";
  return nullptr;
}

std::vector<std::string> built_variants()
{
  std::vector<std::string> names{"baseline", "handwritten"};
#if FRENET_HAVE_TRANSLATED
  names.push_back("translated");
#endif
#if FRENET_HAVE_SIMULINK
  names.push_back("simulink");
#endif
  return names;
}

}  // namespace frenet
