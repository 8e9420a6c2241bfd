// unified_diff: exact hunks for small cases (context, merging, missing final newline).
#include <catch2/catch.hpp>

#include "pipeline/unified_diff.h"

namespace gc2cl {
namespace {

TEST_CASE("unified diff hunks") {
  struct Case {
    const char* name;
    std::string a, b, expected;
  };
  const Case cases[] = {
      {"equal texts give no diff", "x\ny\n", "x\ny\n", ""},
      {"one changed line with context",
       "1\n2\n3\n4\n5\n6\n7\n8\n", "1\n2\n3\n4\nFIVE\n6\n7\n8\n",
       "--- a/f.cu\n+++ b/f.cpp\n@@ -2,7 +2,7 @@\n 2\n 3\n 4\n-5\n+FIVE\n 6\n 7\n 8\n"},
      {"insertion at the top",
       "a\nb\n", "#include \"h\"\na\nb\n",
       "--- a/f.cu\n+++ b/f.cpp\n@@ -1,2 +1,3 @@\n+#include \"h\"\n a\n b\n"},
      {"everything deleted", "a\nb\n", "",
       "--- a/f.cu\n+++ b/f.cpp\n@@ -1,2 +0,0 @@\n-a\n-b\n"},
      {"missing final newline",
       "a\nb", "a\nc",
       "--- a/f.cu\n+++ b/f.cpp\n@@ -1,2 +1,2 @@\n a\n-b\n\\ No newline at end of file\n+c\n"
       "\\ No newline at end of file\n"},
      {"two distant changes make two hunks",
       "1\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\n12\n", "X\n2\n3\n4\n5\n6\n7\n8\n9\n10\n11\nY\n",
       "--- a/f.cu\n+++ b/f.cpp\n@@ -1,4 +1,4 @@\n-1\n+X\n 2\n 3\n 4\n@@ -9,4 +9,4 @@\n 9\n 10\n"
       " 11\n-12\n+Y\n"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    CHECK(unified_diff(c.a, c.b, "a/f.cu", "b/f.cpp") == c.expected);
  }
}

TEST_CASE("a large diff is minimal: one moved block") {
  std::string a, b;
  for (int i = 0; i < 2000; ++i) a += "line " + std::to_string(i) + "\n";
  b = a;
  b.insert(b.find("line 1000\n"), "new 1\nnew 2\n");
  const std::string d = unified_diff(a, b, "a/x", "b/x");
  CHECK(d == "--- a/x\n+++ b/x\n@@ -998,6 +998,8 @@\n line 997\n line 998\n line 999\n+new 1\n"
             "+new 2\n line 1000\n line 1001\n line 1002\n");
}

}  // namespace
}  // namespace gc2cl
