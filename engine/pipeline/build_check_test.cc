// --check helpers: compiler message parsing, OpenCL build log normalisation, output -> source lines.
#include <catch2/catch.hpp>

#include "pipeline/build_check.h"

using namespace gc2cl;

TEST_CASE("parse_compiler_messages reads gcc/clang lines and skips the rest", "[check]") {
  const std::string out =
      "In file included from x.cpp:1:\n"
      "/tmp/o/a.cpp:33:3: error: 'n' was not declared in this scope\n"
      "   33 |   n++;\n"
      "a.h:4: warning: no column here\n"
      "C:/odd:path.cpp:7:1: fatal error: x.h: No such file or directory\n"
      "error: no location\n";
  const auto m = parse_compiler_messages(out);
  REQUIRE(m.size() == 3);
  CHECK(m[0].file == "/tmp/o/a.cpp");
  CHECK(m[0].line == 33);
  CHECK(m[0].col == 3);
  CHECK(m[0].severity == "error");
  CHECK(m[0].message == "'n' was not declared in this scope");
  CHECK(m[1].file == "a.h");
  CHECK(m[1].line == 4);
  CHECK(m[1].col == 0);
  CHECK(m[1].severity == "warning");
  CHECK(m[2].file == "C:/odd:path.cpp");
  CHECK(m[2].severity == "fatal error");
}

TEST_CASE("normalize_build_log names the .cl and puts the severity after the location", "[check]") {
  CHECK(normalize_build_log("error: /root/.cache/pocl/kcache/tempfile_Ab12.cl:21:12: use of x\n"
                            "    b[i] = x(b[i]);\n",
                            "scale.cl") ==
        "scale.cl:21:12: error: use of x\n    b[i] = x(b[i]);\n");
  CHECK(normalize_build_log("/tmp/k/input.cl:3:1: warning: w", "a.cl") == "a.cl:3:1: warning: w");
  CHECK(normalize_build_log("a.cl:3:1: error: e", "a.cl") == "a.cl:3:1: error: e");
  CHECK(normalize_build_log("gc2cl_device.h:9:2: error: e", "a.cl") ==
        "gc2cl_device.h:9:2: error: e");
  CHECK(normalize_build_log("3 warnings generated.", "a.cl") == "3 warnings generated.");
}

TEST_CASE("LineMap maps output lines to the original through provenance", "[check]") {
  auto original = std::make_shared<const SourceText>("k.cu", "int a;\nint b;\nint c;\n");
  const Document doc = Document::from_source("k.cl", original);
  // Insert a generated line at the top: output line 2 is original line 1.
  const Document edited = doc.with_edits({Edit{Span{0, 0}, "/* generated */\n", "test/gen"}});
  const LineMap map(edited);
  int line = 0, col = 0;
  REQUIRE(map.map(2, 5, &line, &col));
  CHECK(line == 1);
  CHECK(col == 5);
  REQUIRE(map.map(4, 1, &line, &col));
  CHECK(line == 3);
  CHECK(map.source_path() == "k.cu");
  CHECK_FALSE(map.map(99, 1, &line, &col));
}

TEST_CASE("run_process captures output and the exit status", "[check]") {
  ProcessResult ok = run_process({"sh", "-c", "echo out; echo err >&2; exit 3"});
  CHECK(ok.ran);
  CHECK(ok.status == 3);
  CHECK(ok.output == "out\nerr\n");
  ProcessResult missing = run_process({"gc2cl-no-such-program-xyz"});
  CHECK_FALSE(missing.ran);
}
