// Aggregated kernel and transfer timings (count, total, median per name) for GC2CL_PROFILE and
// gc2cl::profile_snapshot(). Pure C++: the OpenCL side feeds it durations read from events.
#ifndef GC2CL_RUNTIME_PROFILE_STATS_H
#define GC2CL_RUNTIME_PROFILE_STATS_H

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "opencl_helper.h"

namespace gc2cl {

class ProfileStats {
 public:
  void add(ProfileKind kind, const std::string& name, double ms, uint64_t bytes);
  ProfileSnapshot snapshot() const;  // enabled is left false; the caller sets it
  void reset() { m_series.clear(); }
  bool empty() const { return m_series.empty(); }

 private:
  struct Series {
    std::vector<double> ms;
    uint64_t bytes = 0;
  };
  std::map<std::pair<ProfileKind, std::string>, Series> m_series;
};

double median_of(std::vector<double> values);  // 0 for none; mean of the middle two for even counts
// The table printed at exit: one line per kernel/transfer, then the totals.
std::string format_profile(const ProfileSnapshot& snapshot);

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_PROFILE_STATS_H
