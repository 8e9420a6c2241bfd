// Pointers into __shared__ tiles keep __local: which declarations and casts get it, and which not.
// The numbers are checked on a device by tests/golden/simulink_ert (gc2cl verify).
#include <catch2/catch.hpp>

#include <algorithm>

#include "translate/local_pointers.h"

using namespace gc2cl;

namespace {

std::string apply(const std::string& body, const std::set<std::string>& shared) {
  std::vector<LocalPointerEdit> edits = local_pointer_edits(body, Span{0, body.size()}, shared);
  std::stable_sort(edits.begin(), edits.end(), [](const LocalPointerEdit& a, const LocalPointerEdit& b) {
    return a.span.begin < b.span.begin;
  });
  std::string out;
  std::size_t pos = 0;
  for (const LocalPointerEdit& e : edits) {
    out += body.substr(pos, e.span.begin - pos) + e.text;
    pos = e.span.end;
  }
  return out + body.substr(pos);
}

}  // namespace

TEST_CASE("local pointers: a pointer assigned from a tile, through casts and other pointers") {
  const std::string body =
      "{\n"
      "  float4 r;\n"
      "  real32_T *aPtr;\n"
      "  real32_T *row;\n"
      "  real32_T *out_p;\n"
      "  aPtr = (real32_T *)tile;\n"
      "  row = aPtr + 4 * i;\n"
      "  out_p = out;\n"
      "  r = *(float4 *)&row[0];\n"
      "  y = *(const float4 *)&in[0];\n"
      "}\n";
  const std::string got = apply(body, {"tile"});
  CHECK(got.find("  __local real32_T *aPtr;\n") != std::string::npos);
  CHECK(got.find("  __local real32_T *row;\n") != std::string::npos);
  CHECK(got.find("aPtr = (__local real32_T *)tile;") != std::string::npos);
  CHECK(got.find("r = *(__local float4 *)&row[0];") != std::string::npos);
  // Pointers into global memory are left to the address-space rules.
  CHECK(got.find("  real32_T *out_p;\n") != std::string::npos);
  CHECK(got.find("y = *(const float4 *)&in[0];") != std::string::npos);
}

TEST_CASE("local pointers: nothing without a tile, and arithmetic is not a cast") {
  const std::string body = "{\n  real32_T *p;\n  p = (real32_T *)buf;\n  x = (a * b);\n}\n";
  CHECK(apply(body, {}) == body);
  CHECK(apply(body, {"tile"}) == body);
  const std::string direct = "{\n  int32_T *q;\n  q = &tile[3];\n  x = (a * tile[0]);\n}\n";
  CHECK(apply(direct, {"tile"}) == "{\n  __local int32_T *q;\n  q = &tile[3];\n  x = (a * tile[0]);\n}\n");
}

TEST_CASE("local pointers: a comparison is not an assignment, and qualified pointers stay") {
  const std::string body =
      "{\n  real32_T *p;\n  __local real32_T *q;\n  if (p == tile) {}\n  q = tile;\n}\n";
  CHECK(apply(body, {"tile"}) == body);
}
