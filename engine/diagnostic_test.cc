// format_diagnostic: the exact text of every location/rule/hint combination.
#include "diagnostic.h"

#include <catch2/catch.hpp>

namespace gc2cl {
namespace {

TEST_CASE("diagnostic: format, character for character") {
  struct Case {
    Diagnostic d;
    std::string expected;
  };
  const Case cases[] = {
      {{"GC2CL-E012", Severity::Error, "a.cu", 12, 5, "gpucoder/launch", "bad launch", ""},
       "a.cu:12:5: error[GC2CL-E012] rule gpucoder/launch: bad launch"},
      {{"GC2CL-E012", Severity::Error, "a.cu", 12, 5, "gpucoder/launch", "bad launch", "fix it"},
       "a.cu:12:5: error[GC2CL-E012] rule gpucoder/launch: bad launch\n  hint: fix it"},
      {{"GC2CL-W201", Severity::Warning, "a.cu", 12, 0, "r", "m", ""},
       "a.cu:12: warning[GC2CL-W201] rule r: m"},
      {{"GC2CL-W201", Severity::Warning, "a.cu", 0, 0, "r", "m", ""},
       "a.cu: warning[GC2CL-W201] rule r: m"},
      {{"GC2CL-W201", Severity::Warning, "a.cu", 0, 7, "r", "m", ""},
       "a.cu: warning[GC2CL-W201] rule r: m"},
      {{"GC2CL-N001", Severity::Note, "", 0, 0, "r", "m", "h"},
       "note[GC2CL-N001] rule r: m\n  hint: h"},
      {{"GC2CL-E001", Severity::Error, "dir/b.cu", 3, 1, "", "no rule", ""},
       "dir/b.cu:3:1: error[GC2CL-E001]: no rule"},
      {{"GC2CL-E001", Severity::Error, "", 0, 0, "", "bare", ""}, "error[GC2CL-E001]: bare"},
  };
  for (const Case& c : cases) {
    std::string actual = format_diagnostic(c.d);
    INFO("actual: " << actual);
    CHECK(actual == c.expected);
  }
}

TEST_CASE("diagnostic: severity names") {
  CHECK(std::string(severity_name(Severity::Note)) == "note");
  CHECK(std::string(severity_name(Severity::Warning)) == "warning");
  CHECK(std::string(severity_name(Severity::Error)) == "error");
}

}  // namespace
}  // namespace gc2cl
