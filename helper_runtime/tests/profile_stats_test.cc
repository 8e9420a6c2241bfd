// Profile aggregation: counts, totals, medians, ordering, summary text.
#include <catch2/catch.hpp>

#include "profile_stats.h"

TEST_CASE("median", "[profile]") {
  CHECK(gc2cl::median_of({}) == 0.0);
  CHECK(gc2cl::median_of({3.0}) == 3.0);
  CHECK(gc2cl::median_of({5.0, 1.0, 3.0}) == 3.0);
  CHECK(gc2cl::median_of({4.0, 1.0, 3.0, 2.0}) == 2.5);
}

TEST_CASE("snapshot aggregates per kind and name", "[profile]") {
  gc2cl::ProfileStats s;
  s.add(gc2cl::ProfileKind::transfer, "HtoD", 0.5, 100);
  s.add(gc2cl::ProfileKind::kernel, "k2", 2.0, 0);
  s.add(gc2cl::ProfileKind::kernel, "k1", 1.0, 0);
  s.add(gc2cl::ProfileKind::kernel, "k1", 3.0, 0);
  s.add(gc2cl::ProfileKind::kernel, "k1", 2.0, 0);
  s.add(gc2cl::ProfileKind::transfer, "HtoD", 1.5, 50);
  const gc2cl::ProfileSnapshot snap = s.snapshot();
  REQUIRE(snap.entries.size() == 3);
  CHECK(snap.entries[0].name == "k1");
  CHECK(snap.entries[0].count == 3);
  CHECK(snap.entries[0].total_ms == 6.0);
  CHECK(snap.entries[0].median_ms == 2.0);
  CHECK(snap.entries[1].name == "k2");
  CHECK(snap.entries[2].name == "HtoD");
  CHECK(snap.entries[2].kind == gc2cl::ProfileKind::transfer);
  CHECK(snap.entries[2].bytes == 150);
  CHECK(snap.entries[2].median_ms == 1.0);
  CHECK(snap.kernel_count == 4);
  CHECK(snap.kernel_ms == 8.0);
  CHECK(snap.transfer_count == 2);
  CHECK(snap.transfer_ms == 2.0);
  const std::string text = gc2cl::format_profile(snap);
  CHECK(text.find("kernel   k1                                              3        6.000       2.0000") !=
        std::string::npos);
  CHECK(text.find("total: 4 kernels 8.000 ms, 2 transfers 2.000 ms") != std::string::npos);
  s.reset();
  CHECK(s.empty());
}
