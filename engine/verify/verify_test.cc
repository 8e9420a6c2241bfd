// verify's pure parts: output comparison (ULPs, rtol, NaN, counts), the harness output format,
// seeded inputs, and entry points read from the Frenet export's header.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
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

TEST_CASE("verify: half precision compares as numbers, NaN payloads alike", "[verify]") {
  const Tolerance ulp4;
  // 0x3c00 = 1.0; 0x3c04 is 4 half ulps above; 0x3c05 five.
  CHECK(compare_output("h", ElemType::F16, 1, bytes_of<uint16_t>({0x3c00}), 1, bytes_of<uint16_t>({0x3c04}), ulp4).pass);
  const OutputComparison five =
      compare_output("h", ElemType::F16, 1, bytes_of<uint16_t>({0x3c00}), 1, bytes_of<uint16_t>({0x3c05}), ulp4);
  CHECK_FALSE(five.pass);
  CHECK(five.max_ulp_error == 5);
  CHECK(five.reference_value == "1");
  // Two NaNs with other payloads (0xfe00, 0xffff) are equal; NaN against Inf is not.
  CHECK(compare_output("h", ElemType::F16, 1, bytes_of<uint16_t>({0xfe00}), 1, bytes_of<uint16_t>({0xffff}), ulp4).pass);
  CHECK_FALSE(compare_output("h", ElemType::F16, 1, bytes_of<uint16_t>({0x7e00}), 1, bytes_of<uint16_t>({0x7c00}), ulp4).pass);
  // +0 and -0 are equal.
  CHECK(compare_output("h", ElemType::F16, 1, bytes_of<uint16_t>({0x0000}), 1, bytes_of<uint16_t>({0x8000}), ulp4).pass);
}

namespace {
// weigh(const real_T w_data[], const int32_T w_size[2], const emxArray_real_T *x, emxArray_real_T *y)
EntryPoint variable_size_entry() {
  std::vector<Diagnostic> d;
  const std::vector<EntryPoint> e = find_entry_points(GC2CL_SOURCE_ROOT "/tests/golden/variable_size_io/input", &d);
  REQUIRE(e.size() == 2);  // clamp01 (internal: its own header, not the project's) and weigh
  CHECK(e[0].name == "clamp01");
  CHECK(e[0].internal);
  CHECK_FALSE(e[1].internal);
  return e[1];
}
}  // namespace

TEST_CASE("verify: variable-size and emxArray parameters are read from the prototype", "[verify]") {
  const EntryPoint w = variable_size_entry();
  CHECK(w.name == "weigh");
  REQUIRE(w.unsupported.empty());
  using Role = EntryParam::Role;
  REQUIRE(w.params.size() == 4);
  CHECK(w.params[0].role == Role::VarIn);
  CHECK(w.params[0].count == 64);  // cudaMalloc(&gpu_w_data, 512ULL): 64 doubles
  CHECK(w.params[0].size_param == 1);
  CHECK(w.params[0].dims == std::vector<int>{1, -1});  // the code reads w_size[1] only
  CHECK(w.params[1].role == Role::SizeIn);
  CHECK(w.params[2].role == Role::EmxIn);
  CHECK(w.params[2].data_type == "real_T");
  CHECK(w.params[2].dims == std::vector<int>{-1, -1});
  CHECK(w.params[3].role == Role::EmxOut);  // emxEnsureCapacity_real_T(y, ...) sizes it
  const std::vector<HarnessOutput> outs = harness_outputs(w);
  REQUIRE(outs.size() == 2);
  CHECK(outs[0].name == "y.size");
  CHECK(outs[1].name == "y");
}

TEST_CASE("verify: variable-size inputs take one length per run kind", "[verify]") {
  const EntryPoint w = variable_size_entry();
  auto sizes_at = [](const std::string& in, std::size_t offset) {
    int32_t s[2];
    std::memcpy(s, in.data() + offset, sizeof s);
    return std::vector<int32_t>{s[0], s[1]};
  };
  for (int run = 0; run < 4; ++run) {
    const std::string in = make_inputs(w, 1, run);
    CHECK(in.size() == input_bytes(w, in));
    const std::vector<int32_t> ws = sizes_at(in, 0);
    CHECK(ws[0] == 1);
    const std::size_t x_at = 8 + static_cast<std::size_t>(ws[1]) * 8;
    const std::vector<int32_t> xs = sizes_at(in, x_at);
    CHECK(xs[0] == ws[1]);  // one length for every variable dimension of the run
    CHECK(xs[1] == ws[1]);
    CHECK(in.size() == x_at + 8 + static_cast<std::size_t>(xs[0]) * xs[1] * 8);
    if (run == 1) CHECK(ws[1] == 0);         // zeros: empty
    if (run == 2) CHECK(ws[1] == 1);         // edge: one element
    if (run == 3) CHECK(ws[1] % 2 == 1);     // signed: odd
    if (run == 0) CHECK(ws[1] >= 2);
  }
  // A file whose sizes ask for more than it holds is detected.
  std::string in = make_inputs(w, 1, 0);
  CHECK(input_bytes(w, in.substr(0, in.size() - 8)) != in.size() - 8);
}

TEST_CASE("verify: a MEX entry point's emlrtStack is handed in, not read", "[verify]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "gc2cl_verify_mex_entry";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream h(dir / "mexy.h");
    h << "#include \"emlrt.h\"\n#include \"rtwtypes.h\"\n"
         "void mexy(const emlrtStack *sp, const real_T x[4], real_T y[4]);\n";
  }
  std::vector<Diagnostic> d;
  const std::vector<EntryPoint> e = find_entry_points(dir.string(), &d);
  fs::remove_all(dir);
  REQUIRE(e.size() == 1);
  CHECK(e[0].unsupported.empty());
  REQUIRE(e[0].params.size() == 3);
  CHECK(e[0].params[0].role == EntryParam::Role::Workspace);
  CHECK(input_bytes(e[0], "") == 8 * 8);  // x and y (in/out, so initialised too); sp takes none
  CHECK(make_harness(e[0], "", false).find("mexy(&p0, p1, p2)") != std::string::npos);
}

TEST_CASE("verify: a cell array output is driven, a cell array input is not", "[verify]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "gc2cl_verify_cell_entry";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream t(dir / "cells_types.h");
    t << "#include \"rtwtypes.h\"\n"
         "struct emxArray_real32_T { real32_T *data; int32_T *size; int32_T allocatedSize;\n"
         "  int32_T numDimensions; boolean_T canFreeData; };\n"
         "struct cell_wrap_0 { emxArray_real32_T *f1; };\n"
         "struct emxArray_cell_wrap_0 { cell_wrap_0 *data; int32_T *size; int32_T allocatedSize;\n"
         "  int32_T numDimensions; boolean_T canFreeData; };\n";
    std::ofstream h(dir / "cells.h");
    h << "#include \"cells_types.h\"\nvoid cells(real_T n, emxArray_cell_wrap_0 *y);\n";
    std::ofstream c(dir / "cells.cu");
    c << "void cells(real_T n, emxArray_cell_wrap_0 *y) {\n  y->size[1] = 3;\n"
         "  emxEnsureCapacity_cell_wrap_0(y, 0);\n}\n";
    std::ofstream h2(dir / "split.h");
    h2 << "#include \"cells_types.h\"\nvoid split(const emxArray_cell_wrap_0 *x);\n";
  }
  std::vector<Diagnostic> d;
  const std::vector<EntryPoint> e = find_entry_points(dir.string(), &d);
  fs::remove_all(dir);
  REQUIRE(e.size() == 2);
  const EntryPoint& cells = e[0];
  CHECK(cells.unsupported.empty());
  REQUIRE(cells.params.size() == 2);
  CHECK(cells.params[1].role == EntryParam::Role::EmxOut);
  CHECK(cells.params[1].cell_type == "cell_wrap_0");
  CHECK(cells.params[1].data_type == "real32_T");
  CHECK(cells.params[1].elem == ElemType::F32);
  const std::vector<HarnessOutput> outs = harness_outputs(cells);
  REQUIRE(outs.size() == 3);
  CHECK(outs[0].name == "y.size");
  CHECK(outs[1].name == "y{}.size");
  CHECK(outs[2].name == "y{}");
  CHECK(make_harness(cells, "", false).find("p1.data[k].f1->data") != std::string::npos);
  CHECK(e[1].name == "split");
  CHECK(e[1].unsupported.find("cell array input") != std::string::npos);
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

TEST_CASE("verify: arrays the entry point hands to a kernel as they are go to the device", "[verify]") {
  std::vector<Diagnostic> d;
  const std::vector<EntryPoint> e = find_entry_points(GC2CL_SOURCE_ROOT "/tests/golden/device_pointer_params/input", &d);
  REQUIRE(e.size() == 1);
  REQUIRE(e[0].params.size() == 2);
  CHECK(e[0].params[0].on_device);
  CHECK(e[0].params[1].on_device);
  const std::string h = make_harness(e[0], "", false);
  CHECK(h.find("gpu_io(p0_dev, p1_dev)") != std::string::npos);
  CHECK(h.find("cudaMemcpy(p1, p1_dev, sizeof p1, cudaMemcpyDeviceToHost)") != std::string::npos);
  CHECK(h.find("cudaMemcpy(p0, p0_dev") == std::string::npos);  // const: not copied back
  // The Frenet entry point copies its inputs itself: nothing is on the device.
  const EntryPoint f = find_entry_points(GC2CL_SOURCE_ROOT "/frenet_case/gpucoder_export", &d)[0];
  for (const EntryParam& p : f.params) CHECK_FALSE(p.on_device);
}

namespace fs = std::filesystem;

TEST_CASE("verify: struct parameters are flattened into leaves, nested structs and fixed arrays included",
          "[verify]") {
  const fs::path dir = fs::temp_directory_path() / "gc2cl_verify_struct_leaves";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream t(dir / "bus_types.h");
    t << "#include \"rtwtypes.h\"\n#define BUS_N (3)\n"
         "struct inner_T { real32_T gain; creal_T z; };\n"
         "struct bus_tag { real_T pos[BUS_N]; inner_T in[2]; int32_T grid[2][4]; boolean_T ok; };\n"
         "typedef struct bus_tag bus_T;\n"
         "struct bad_T { real_T *p; };\n";
    std::ofstream h(dir / "bus.h");
    h << "#include \"bus_types.h\"\nextern void bus(const bus_T *u, bus_T *y);\n";
    std::ofstream h2(dir / "badbus.h");
    h2 << "#include \"bus_types.h\"\nextern void badbus(const bad_T *u);\n";
  }
  std::vector<Diagnostic> d;
  const std::vector<EntryPoint> e = find_entry_points(dir.string(), &d);
  REQUIRE(e.size() == 2);
  const EntryPoint& bad = e[0];
  CHECK(bad.name == "badbus");
  CHECK(bad.unsupported.find("field 'real_T *p' of 'bad_T' is not a value or a fixed array") != std::string::npos);
  const EntryPoint& bus = e[1];
  REQUIRE(bus.unsupported.empty());
  REQUIRE(bus.params.size() == 2);
  CHECK(bus.params[0].role == EntryParam::Role::ArrayIn);  // const bus_T *: one record in
  CHECK(bus.params[1].role == EntryParam::Role::InOut);
  std::vector<std::string> paths;
  std::uint64_t elements = 0;
  for (const EntryParam::Leaf& l : bus.params[1].fields) {
    paths.push_back(l.path);
    elements += l.count;
  }
  CHECK(paths == std::vector<std::string>{".pos", ".in[0].gain", ".in[0].z", ".in[1].gain", ".in[1].z", ".grid", ".ok"});
  CHECK(elements == 3 + 1 + 2 + 1 + 2 + 8 + 1);  // creal_T: 2 per value; grid: 2 x 4
  const std::vector<HarnessOutput> outs = harness_outputs(bus);
  REQUIRE(outs.size() == 7);
  CHECK(outs[2].name == "y.in[0].z");
  CHECK(outs[2].elem == ElemType::F64);
  // The input file holds every leaf of every input record: 3*8 + 4 + 2*8 + 4 + 2*8 + 8*4 + 1 bytes.
  CHECK(make_inputs(bus, 1, 0).size() == 2 * (24 + 4 + 16 + 4 + 16 + 32 + 1));
  fs::remove_all(dir);
}

TEST_CASE("verify: accuracy mode passes what stays within twice the reference's own rounding error",
          "[verify]") {
  // Element 0: the translation is 1e-12 off and the reference moves by 1e-12 when rounding
  // otherwise: within 2x. Element 1: 1e-9 off against the same spread: a mismatch.
  const std::string ref = bytes_of<double>({1.0, 2.0});
  const std::string up = bytes_of<double>({1.0 + 1e-12, 2.0 + 1e-12});
  const std::string down = bytes_of<double>({1.0 - 1e-12, 2.0});
  const std::string got = bytes_of<double>({1.0 + 1e-12, 2.0 + 1e-9});
  Tolerance t;  // the default: 4 ulp, accuracy 2
  const OutputComparison c = compare_output("y", ElemType::F64, 2, ref, 2, got, t, nullptr, {&up, &down});
  CHECK_FALSE(c.pass);
  CHECK(c.mismatches == 1);
  CHECK(c.first_index == 1);
  CHECK(c.within_accuracy == 1);
  CHECK(c.max_reference_error == Approx(1e-12).epsilon(1e-3));
  // Without the directed-rounding runs (or with --ulp, accuracy 0) only the ulp bound applies.
  CHECK(compare_output("y", ElemType::F64, 2, ref, 2, got, t).mismatches == 2);
  t.accuracy = 0;
  CHECK(compare_output("y", ElemType::F64, 2, ref, 2, got, t, nullptr, {&up, &down}).mismatches == 2);
}

TEST_CASE("verify: accuracy mode's floor is the output's RMS rounding error (transforms spread it)",
          "[verify]") {
  // Element 1 does not move under directed rounding, but the output's others do by 1e-12: its
  // 1.5e-12 difference is within twice the RMS (~1.15e-12 here).
  const std::string ref = bytes_of<double>({1.0, 2.0, 3.0, 4.0});
  const std::string up = bytes_of<double>({1.0 + 1e-12, 2.0, 3.0 + 1e-12, 4.0 + 1e-12});
  const std::string got = bytes_of<double>({1.0, 2.0 + 1.5e-12, 3.0, 4.0});
  const OutputComparison c = compare_output("y", ElemType::F64, 4, ref, 4, got, Tolerance{}, nullptr, {&up});
  CHECK(c.pass);
  CHECK(c.within_accuracy == 1);
}

TEST_CASE("verify: the MATLAB arguments block's defaults, left in comments, are read per parameter",
          "[verify]") {
  const fs::path dir = fs::temp_directory_path() / "gc2cl_verify_argument_defaults";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream h(dir / "band.h");
    h << "#include \"rtwtypes.h\"\nextern void band(real_T fs, const real_T lims[2], boolean_T wrap, real_T y[4]);\n";
    std::ofstream c(dir / "band.cu");
    c << "#include \"band.h\"\n"
         "void band(real_T fs, const real_T lims[2], boolean_T wrap, real_T y[4])\n{\n"
         "  // 'band:4' fs (1,1) double = 1000\n"
         "  // 'band:5' lims (1,2) double {mustBePositive} = [1 300]\n"
         "  // 'band:6' wrap (1,1) logical = true\n"
         "  y[0] = fs;\n}\n";
  }
  std::vector<Diagnostic> d;
  const std::vector<EntryPoint> e = find_entry_points(dir.string(), &d);
  REQUIRE(e.size() == 1);
  REQUIRE(e[0].params.size() == 4);
  CHECK(e[0].params[0].defaults == std::vector<double>{1000});
  CHECK(e[0].params[1].defaults == std::vector<double>{1, 300});
  CHECK(e[0].params[2].defaults == std::vector<double>{1});
  CHECK(e[0].params[3].defaults.empty());
  // The search's first attempt hands them in: fs, lims, wrap.
  std::string kind;
  const std::string in = make_search_inputs(e[0], 1, 0, &kind);
  CHECK(kind.rfind("search: argument defaults", 0) == 0);
  REQUIRE(in.size() == 8 + 16 + 1 + 32);  // y[4] is in/out: it takes inputs too
  double fs = 0, lims[2] = {0, 0};
  std::memcpy(&fs, in.data(), 8);
  std::memcpy(lims, in.data() + 8, 16);
  CHECK(fs == 1000);
  CHECK(lims[0] == 1);
  CHECK(lims[1] == 300);
  CHECK(in[24] == 1);
  fs::remove_all(dir);
}
