// SourceText: the per-byte mask, the two views, the line index and unterminated literals.
#include "source_text.h"

#include <catch2/catch.hpp>
#include <algorithm>
#include <string>

namespace gc2cl {
namespace {

// One letter per byte: c code, l line comment, b block comment, s string, h char, p directive.
std::string mask_letters(const SourceText& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    switch (s.kind(i)) {
      case ByteKind::Code: out += 'c'; break;
      case ByteKind::LineComment: out += 'l'; break;
      case ByteKind::BlockComment: out += 'b'; break;
      case ByteKind::String: out += 's'; break;
      case ByteKind::Char: out += 'h'; break;
      case ByteKind::Preprocessor: out += 'p'; break;
    }
  }
  return out;
}

struct MaskCase {
  std::string input;
  std::string mask;
  std::string code_view;
  std::string pp_view;
  bool unterminated;
  std::size_t unterminated_offset;
};

TEST_CASE("source_text: mask and views for every byte kind") {
  const MaskCase cases[] = {
      {"a // c\nb", "ccllllcc", "a     \nb", "a     \nb", false, 0},
      {"a /* c\n */ b", "ccbbbbbbbbcc", "a     \n    b", "a     \n    b", false, 0},
      {"x = \"a\\\"b\";", "ccccssssssc", "x = \"    \";", "x = \"    \";", false, 0},
      {"c = '\\'';", "cccchhhhc", "c = '  ';", "c = '  ';", false, 0},
      {"s = \"/*\"; t", "ccccssssccc", "s = \"  \"; t", "s = \"  \"; t", false, 0},
      {"s = \"//\"; t", "ccccssssccc", "s = \"  \"; t", "s = \"  \"; t", false, 0},
      {"/* \" */ x", "bbbbbbbcc", "        x", "        x", false, 0},
      {"c = '\"'; s = \"a'b\";", "cccchhhccccccsssssc", "c = ' '; s = \"   \";",
       "c = ' '; s = \"   \";", false, 0},
      {"s = \"a\\\\\"; t", "ccccsssssccc", "s = \"   \"; t", "s = \"   \"; t", false, 0},
      // Raw strings: the delimiter decides the end, `)"` inside does not.
      {"r = R\"xy(a)\"b)xy\" + 1;", "ccccsssssssssssssccccc", "r =  \"          \" + 1;",
       "r =  \"          \" + 1;", false, 0},
      {"R\"d(a\nb)d\" x", "sssssssssscc", " \"   \n   \" x", " \"   \n   \" x", false, 0},
      {"r = u8R\"(q)\" L\"w\" u'c' U\"d\";", "ccccsssssssscsssschhhhcssssc",
       "r =    \"   \"  \" \"  ' '  \" \";", "r =    \"   \"  \" \"  ' '  \" \";", false, 0},
      {"p = L'a';", "cccchhhhc", "p =  ' ';", "p =  ' ';", false, 0},
      {"FOOR\"x\";", "ccccsssc", "FOOR\" \";", "FOOR\" \";", false, 0},  // FOOR is no prefix
      {"\"a\"\"b\"", "ssssss", "\" \"\" \"", "\" \"\" \"", false, 0},
      // Preprocessor lines, continuations, comments inside them.
      {"#define X \\\n  1\nint y;", "pppppppppppppppccccccc", "           \n   \nint y;",
       "#define X \\\n  1\nint y;", false, 0},
      {"#include \"a.h\" // c\nz", "pppppppppppppppllllcc", "                   \nz",
       "#include \"a.h\"     \nz", false, 0},
      {"#include <a.h> /* c */\nz", "pppppppppppppppbbbbbbbcc", "                      \nz",
       "#include <a.h>        \nz", false, 0},
      {"  # pragma once\nq", "ccpppppppppppppcc", "               \nq", "  # pragma once\nq",
       false, 0},
      {"#define Y /* a\n b */ 2\nk", "ppppppppppbbbbbbbbbbppcc", "              \n       \nk",
       "#define Y     \n      2\nk", false, 0},
      {"#if A // x \\\ncontinued\ny", "ppppppllllllllllllllllcc", "            \n         \ny",
       "#if A       \n         \ny", false, 0},
      {"a # b\nc", "ccccccc", "a # b\nc", "a # b\nc", false, 0},            // not at line start
      {"x = 1 + \\\n#y", "cccccccccccc", "x = 1 + \\\n#y", "x = 1 + \\\n#y", false, 0},
      {"#error don't\nx", "ppppppppppppcc", "            \nx", "#error don't\nx", false, 0},
      {"// a \\\n b\nc", "lllllllllcc", "      \n  \nc", "      \n  \nc", false, 0},
      // Bytes that must survive: CRLF, BOM, non-UTF-8, NUL, no final newline, digit separators.
      {"a\r\n// b\r\nc", "ccclllllcc", "a\r\n     \nc", "a\r\n     \nc", false, 0},
      {"\xEF\xBB\xBFint\xFF x;", "cccccccccc", "\xEF\xBB\xBFint\xFF x;",
       "\xEF\xBB\xBFint\xFF x;", false, 0},
      {std::string("a\0b\0", 4), "cccc", std::string("a\0b\0", 4), std::string("a\0b\0", 4),
       false, 0},
      {"int x; // end", "cccccccllllll", "int x;       ", "int x;       ", false, 0},
      {"n = 1'000'000;", "cccccccccccccc", "n = 1'000'000;", "n = 1'000'000;", false, 0},
      // Unterminated literals: recorded, and a string stops at its line's end.
      {"a /* open", "ccbbbbbbb", "a        ", "a        ", true, 2},
      {"s = \"open\nx", "ccccssssscc", "s = \"    \nx", "s = \"    \nx", true, 4},
      {"c = 'x", "cccchh", "c = ' ", "c = ' ", true, 4},
      {"R\"d(never", "sssssssss", " \"       ", " \"       ", true, 0},
  };
  for (const MaskCase& c : cases) {
    SourceText s("t.cu", c.input);
    INFO("input: " << c.input);
    CHECK(s.bytes() == c.input);
    CHECK(mask_letters(s) == c.mask);
    CHECK(s.code_view() == c.code_view);
    CHECK(s.code_and_preprocessor_view() == c.pp_view);
    CHECK(s.code_view().size() == c.input.size());
    CHECK(s.has_unterminated_literal() == c.unterminated);
    if (c.unterminated) CHECK(s.unterminated_offset() == c.unterminated_offset);
  }
}

TEST_CASE("source_text: line_col is 1-based, columns in bytes, CRLF counts the CR") {
  SourceText s("t.cu", "ab\r\ncd\n\nxyz");
  struct Case {
    std::size_t offset;
    int line, col;
  };
  const Case cases[] = {{0, 1, 1}, {1, 1, 2}, {2, 1, 3}, {3, 1, 4}, {4, 2, 1},
                        {6, 2, 3}, {7, 3, 1}, {8, 4, 1}, {10, 4, 3}, {11, 4, 4}};
  CHECK(s.line_count() == 4);
  for (const Case& c : cases) {
    LineCol lc = s.line_col(c.offset);
    INFO("offset " << c.offset << " -> " << lc.line << ":" << lc.col);
    CHECK(lc.line == c.line);
    CHECK(lc.col == c.col);
  }
  SourceText empty("e.cu", "");
  CHECK(empty.line_count() == 1);
  CHECK(empty.line_col(0).line == 1);
  CHECK(empty.code_view().empty());
}

TEST_CASE("source_text: spliced lines are counted as lines") {
  SourceText s("t.cu", "#define A \\\n  1\nx");
  CHECK(s.line_count() == 3);
  CHECK(s.line_col(16).line == 3);
}

}  // namespace
}  // namespace gc2cl
