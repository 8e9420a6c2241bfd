#include "source_text.h"
#include <catch2/catch.hpp>
TEST_CASE("source_text compiles") { gc2cl::SourceText s("a", "int x;"); CHECK(s.size() == 6); }
