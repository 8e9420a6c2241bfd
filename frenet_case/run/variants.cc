#include "variants.h"

#include "entry_point_planner.h"
#include "frenet_baseline.h"
#include "handwritten_planner.h"

namespace frenet {

#if FRENET_HAVE_TRANSLATED
// Defined in translated_planner.cc, compiled into the frenet_translated library.
std::unique_ptr<Planner> make_translated_planner(std::string& error);
#endif

std::unique_ptr<Planner> make_variant(const std::string& name, std::string& error,
                                      bool& unavailable)
{
  unavailable = false;
  if (name == "baseline") return make_entry_point_planner(&frenet_baseline);
  if (name == "handwritten") {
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
  error = "unknown variant '" + name + "' (baseline, translated, handwritten)";
  return nullptr;
}

std::vector<std::string> built_variants()
{
  std::vector<std::string> names{"baseline", "handwritten"};
#if FRENET_HAVE_TRANSLATED
  names.push_back("translated");
#endif
  return names;
}

}  // namespace frenet
