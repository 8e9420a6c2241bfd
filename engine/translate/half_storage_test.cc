// Half precision as storage: what the rewrite makes of reads, stores, locals and conversions, and
// what it reports. The numbers are checked on a device by tests/golden/half_storage (run_main.cc).
#include <catch2/catch.hpp>

#include "translate/half_storage.h"

using namespace gc2cl;

namespace {

std::string apply(const std::string& code, const HalfRewrite& r) {
  std::string out;
  std::size_t pos = 0;
  // Edits come back grouped, not sorted: order them as the split does (insertions first at one
  // offset, in the order given).
  std::vector<HalfEdit> edits = r.edits;
  std::stable_sort(edits.begin(), edits.end(), [](const HalfEdit& a, const HalfEdit& b) {
    if (a.span.begin != b.span.begin) return a.span.begin < b.span.begin;
    return a.span.size() == 0 && b.span.size() != 0;
  });
  for (const HalfEdit& e : edits) {
    out += code.substr(pos, e.span.begin - pos) + e.text;
    pos = e.span.end;
  }
  return out + code.substr(pos);
}

}  // namespace

TEST_CASE("half storage: loads, rounding stores, float locals, conversions") {
  const std::string body =
      "{\n  __half h;\n  h = a[i];\n  y[i] = (a[i] - h) * b.data[i];\n"
      "  b.data[i] = static_cast<__half>(x[i]);\n}";
  const HalfRewrite r = rewrite_half_storage(body, Span{0, body.size()}, {"a", "y"}, {"b"});
  CHECK(r.unsupported.empty());
  CHECK(apply(body, r) ==
        "{\n  float h;\n  h = gc2cl_to_half(vload_half(0, &a[i]));\n"
        "  gc2cl_store_half(&y[i], (vload_half(0, &a[i]) - h) * vload_half(0, &b.data[i]));\n"
        "  gc2cl_store_half(&b.data[i], gc2cl_to_half(x[i]));\n}");
}

TEST_CASE("half storage: uses it cannot express are reported") {
  const std::string compound = "{\n  y[i] += 1.0F;\n}";
  CHECK(rewrite_half_storage(compound, Span{0, compound.size()}, {"y"}, {}).unsupported ==
        "compound assignment or increment of half precision buffer 'y'");
  const std::string passed = "{\n  f(y);\n}";
  CHECK(rewrite_half_storage(passed, Span{0, passed.size()}, {"y"}, {}).unsupported ==
        "half precision buffer 'y' is used other than by subscript");
  const std::string chained = "{\n  z = y[i] = 1.0F;\n}";
  CHECK(rewrite_half_storage(chained, Span{0, chained.size()}, {"y"}, {}).unsupported ==
        "a store to half precision buffer 'y' that is not a statement of its own");
}
