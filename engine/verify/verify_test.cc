// verify's pure parts: output comparison (ULPs, rtol, NaN, counts), the harness output format,
// seeded inputs, and entry points read from the Frenet export's header.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "verify/compare.h"
#include "verify/entry_point.h"
#include "verify/harness.h"
#include "verify/inputs.h"
#include "verify/verify_report.h"

using namespace gc2cl;

namespace {
template <class T>
std::string bytes_of(std::initializer_list<T> values) {
  std::string s;
  for (T v : values) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    s.append(b, sizeof(T));
  }
  return s;
}
const double k_nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("verify: ULP distance orders signed values", "[verify]") {
  CHECK(ulp_distance(1.0, std::nextafter(1.0, 2.0)) == 1);
  CHECK(ulp_distance(0.0, -0.0) == 0);
  const double tiny = std::numeric_limits<double>::denorm_min();
  CHECK(ulp_distance(-tiny, tiny) == 2);
  CHECK(ulp_distance(1.0f, std::nextafter(std::nextafter(1.0f, 2.0f), 2.0f)) == 2);
}

TEST_CASE("verify: floats within the ULP bound pass, NaN equals NaN", "[verify]") {
  double four = 1.0;
  for (int i = 0; i < 4; ++i) four = std::nextafter(four, 2.0);
  const double five = std::nextafter(four, 2.0);
  const Tolerance ulp4;
  CHECK(compare_output("x", ElemType::F64, 2, bytes_of({1.0, k_nan}), 2, bytes_of({four, k_nan}), ulp4).pass);
  const OutputComparison bad =
      compare_output("x", ElemType::F64, 2, bytes_of({1.0, 2.0}), 2, bytes_of({five, 2.0}), ulp4);
  CHECK_FALSE(bad.pass);
  CHECK(bad.first_index == 0);
  CHECK(bad.max_ulp_error == 5);
  CHECK_FALSE(compare_output("x", ElemType::F64, 1, bytes_of({k_nan}), 1, bytes_of({1.0}), ulp4).pass);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_FALSE(compare_output("x", ElemType::F64, 1, bytes_of({inf}), 1, bytes_of({-inf}), ulp4).pass);
}

TEST_CASE("verify: rtol is relative, absolute below magnitude 1", "[verify]") {
  Tolerance t;
  t.rtol = 1e-12;
  CHECK(compare_output("x", ElemType::F64, 1, bytes_of({1000.0}), 1, bytes_of({1000.0 + 5e-10}), t).pass);
  CHECK_FALSE(compare_output("x", ElemType::F64, 1, bytes_of({1000.0}), 1, bytes_of({1000.0 + 5e-9}), t).pass);
  CHECK(compare_output("x", ElemType::F64, 1, bytes_of({1e-20}), 1, bytes_of({5e-13}), t).pass);
  CHECK_FALSE(compare_output("x", ElemType::F64, 1, bytes_of({0.0}), 1, bytes_of({2e-12}), t).pass);
}

TEST_CASE("verify: integers compare exactly, counts must agree", "[verify]") {
  const Tolerance t;
  CHECK(compare_output("n", ElemType::I32, 2, bytes_of<int32_t>({1, -7}), 2, bytes_of<int32_t>({1, -7}), t).pass);
  const OutputComparison c =
      compare_output("n", ElemType::I32, 2, bytes_of<int32_t>({1, -7}), 2, bytes_of<int32_t>({1, -8}), t);
  CHECK_FALSE(c.pass);
  CHECK(c.first_index == 1);
  CHECK(c.reference_value == "-7");
  CHECK(c.translated_value == "-8");
  CHECK_FALSE(compare_output("n", ElemType::U8, 2, bytes_of<uint8_t>({1, 2}), 1, bytes_of<uint8_t>({1}), t).pass);
}

TEST_CASE("verify: harness output files are read back exactly", "[verify]") {
  std::string file = bytes_of<uint64_t>({2}) + bytes_of({1.0, 2.0}) + bytes_of<uint64_t>({1}) + bytes_of<uint8_t>({1});
  std::vector<std::pair<std::uint64_t, std::string>> out;
  REQUIRE(read_outputs(file, {ElemType::F64, ElemType::Bool}, &out));
  CHECK(out[0].first == 2);
  CHECK(out[1].second == std::string(1, '\1'));
  out.clear();
  CHECK_FALSE(read_outputs(file + "x", {ElemType::F64, ElemType::Bool}, &out));
  out.clear();
  CHECK_FALSE(read_outputs(file.substr(0, 20), {ElemType::F64, ElemType::Bool}, &out));
}

TEST_CASE("verify: the Frenet entry point is read from its header", "[verify]") {
  std::vector<Diagnostic> d;
  const std::vector<EntryPoint> e = find_entry_points(GC2CL_SOURCE_ROOT "/frenet_case/gpucoder_export", &d);
  REQUIRE(e.size() == 1);
  const EntryPoint& f = e[0];
  CHECK(f.name == "frenet_planner");
  CHECK(f.unsupported.empty());
  REQUIRE(f.params.size() == 27);
  using Role = EntryParam::Role;
  CHECK(f.params[0].role == Role::ScalarIn);   // s0
  CHECK(f.params[7].role == Role::ArrayIn);    // knots[13]
  CHECK(f.params[7].count == 13);
  CHECK(f.params[20].name == "cost_data");
  CHECK(f.params[20].role == Role::DataOut);
  CHECK(f.params[20].count == 400000);         // from the kernel's and example main's extent
  CHECK(f.params[20].size_param == 21);
  CHECK(f.params[21].role == Role::SizeOut);
  CHECK(f.params[22].elem == ElemType::Bool);
  CHECK(f.params[24].role == Role::InOut);     // real_T *winner
  CHECK(f.params[26].count == 6);              // nextState[6]
  const std::string h = make_harness(f, "frenet_planner", false);
  CHECK(h.find("frenet_planner(p0, p1") != std::string::npos);
  CHECK(h.find("&p24") != std::string::npos);
  CHECK(harness_outputs(f).size() == 7);
}

TEST_CASE("verify: inputs are seeded, per run kind", "[verify]") {
  std::vector<Diagnostic> d;
  const EntryPoint f = find_entry_points(GC2CL_SOURCE_ROOT "/frenet_case/gpucoder_export", &d)[0];
  const std::string a = make_inputs(f, 1, 0);
  CHECK(a == make_inputs(f, 1, 0));
  CHECK(a != make_inputs(f, 2, 0));
  // 7 scalars, knots 13, coef 96, obstacles 24, 10 scalars, then winner, nFeasible, nextState[6]
  // (in/out); the *_data/*_size outputs take none.
  CHECK(a.size() == (7 + 13 + 96 + 24 + 10 + 1 + 1 + 6) * 8);
  const std::string zeros = make_inputs(f, 1, 1);
  CHECK(zeros == std::string(zeros.size(), '\0'));
  double first = 0.0;
  std::memcpy(&first, a.data(), sizeof first);
  CHECK(first >= 0.0);
  CHECK(first < 10.0);
  CHECK(std::string(run_kind(3)) == "signed");
}

TEST_CASE("verify: elements the two poisoned reference runs disagree on are not compared", "[verify]") {
  const Tolerance t;
  const std::string ref = bytes_of<int32_t>({1, 0, 3});
  const std::string alt = bytes_of<int32_t>({1, -1, 3});  // element 1: never written
  const OutputComparison c = compare_output("b", ElemType::I32, 3, ref, 3, bytes_of<int32_t>({1, 77, 3}), t, &alt);
  CHECK(c.pass);
  CHECK(c.undefined == 1);
  CHECK_FALSE(compare_output("b", ElemType::I32, 3, ref, 3, bytes_of<int32_t>({2, 77, 3}), t, &alt).pass);
}

TEST_CASE("verify: a reason quoting non-UTF-8 source bytes still gives a report", "[verify]") {
  VerifyRecord r;
  EntryRecord e;
  e.name = "conv2";
  e.status = "error";
  e.reason = "conv2.cpp:1: error: MATLAB\x99 comment";  // half of gcc's closing quote
  r.entries.push_back(e);
  const std::string json = verify_report_json(r);
  CHECK(json.find("MATLAB\xEF\xBF\xBD comment") != std::string::npos);  // U+FFFD
}
