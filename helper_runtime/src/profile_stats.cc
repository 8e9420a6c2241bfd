#include "profile_stats.h"

#include <algorithm>
#include <cstdio>

namespace gc2cl {

void ProfileStats::add(ProfileKind kind, const std::string& name, double ms, uint64_t bytes) {
  Series& s = m_series[{kind, name}];
  s.ms.push_back(ms);
  s.bytes += bytes;
}

double median_of(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + mid);
  return (lower + upper) / 2.0;
}

ProfileSnapshot ProfileStats::snapshot() const {
  ProfileSnapshot snap;
  for (const auto& entry : m_series) {  // map order: kernels first, then transfers, by name
    ProfileEntry e;
    e.kind = entry.first.first;
    e.name = entry.first.second;
    e.count = entry.second.ms.size();
    for (double ms : entry.second.ms) e.total_ms += ms;
    e.median_ms = median_of(entry.second.ms);
    e.bytes = entry.second.bytes;
    if (e.kind == ProfileKind::kernel) {
      snap.kernel_count += e.count;
      snap.kernel_ms += e.total_ms;
    } else {
      snap.transfer_count += e.count;
      snap.transfer_ms += e.total_ms;
    }
    snap.entries.push_back(e);
  }
  return snap;
}

std::string format_profile(const ProfileSnapshot& snapshot) {
  std::string out = "gc2cl profile (device time from OpenCL events)\n";
  char line[512];
  std::snprintf(line, sizeof line, "  %-8s %-40s %8s %12s %12s %12s\n", "kind", "name", "count",
                "total ms", "median ms", "bytes");
  out += line;
  for (const ProfileEntry& e : snapshot.entries) {
    std::snprintf(line, sizeof line, "  %-8s %-40s %8llu %12.3f %12.4f %12llu\n",
                  e.kind == ProfileKind::kernel ? "kernel" : "transfer", e.name.c_str(),
                  static_cast<unsigned long long>(e.count), e.total_ms, e.median_ms,
                  static_cast<unsigned long long>(e.bytes));
    out += line;
  }
  std::snprintf(line, sizeof line, "  total: %llu kernels %.3f ms, %llu transfers %.3f ms\n",
                static_cast<unsigned long long>(snapshot.kernel_count), snapshot.kernel_ms,
                static_cast<unsigned long long>(snapshot.transfer_count), snapshot.transfer_ms);
  out += line;
  return out;
}

}  // namespace gc2cl
