// The stderr filter that drops PoCL's "N warnings generated." lines during a translate run.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "pipeline/compiler_chatter.h"

using namespace gc2cl;

TEST_CASE("compiler summary lines are recognised, nothing else", "[check]") {
  CHECK(is_compiler_summary_line("1 warning generated."));
  CHECK(is_compiler_summary_line("3 warnings generated."));
  CHECK(is_compiler_summary_line("2 errors generated."));
  CHECK(is_compiler_summary_line("4 warnings and 1 error generated."));
  CHECK_FALSE(is_compiler_summary_line("warnings generated."));
  CHECK_FALSE(is_compiler_summary_line("3 warnings generated. and more"));
  CHECK_FALSE(is_compiler_summary_line("a.cl:3:4: warning: unused variable"));
  CHECK_FALSE(is_compiler_summary_line("3 kernels generated."));
  CHECK_FALSE(is_compiler_summary_line(""));
}

TEST_CASE("the filter passes every other line on, from any thread, and restores stderr", "[check]") {
  char path[] = "/tmp/gc2cl-chatter-XXXXXX";
  const int file = mkstemp(path);
  REQUIRE(file >= 0);
  std::fflush(stderr);
  const int original = dup(STDERR_FILENO);
  REQUIRE(dup2(file, STDERR_FILENO) >= 0);
  {
    CompilerChatterFilter filter;
    std::thread other([] {
      const char text[] = "2 warnings generated.\n";
      const ssize_t n = write(STDERR_FILENO, text, sizeof text - 1);  // no CHECK off the main thread
      (void)n;
    });
    other.join();  // a whole line from another thread, then this thread's
    std::fprintf(stderr, "\rprogress 50%%");
    std::fflush(stderr);
    std::fprintf(stderr, "\nkept line\n1 warning generated.\n12 tail without newline");
    std::fflush(stderr);
  }
  std::fprintf(stderr, "after\n");
  std::fflush(stderr);
  dup2(original, STDERR_FILENO);
  close(original);
  close(file);
  std::ifstream in(path);
  std::stringstream got;
  got << in.rdbuf();
  std::remove(path);
  CHECK(got.str() == "\rprogress 50%\nkept line\n12 tail without newlineafter\n");
}
