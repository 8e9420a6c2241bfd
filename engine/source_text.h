// SourceText: one file's exact bytes, a line index and a per-byte mask saying what each byte is
// (code, comment, string, char literal, preprocessor line). Rules and the structure scan look only
// at code bytes through code_view(); the bytes themselves are never altered (CRLF, non-UTF-8 and a
// missing final newline survive).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "span.h"

namespace gc2cl {

enum class ByteKind : std::uint8_t {
  Code,
  LineComment,
  BlockComment,
  String,        // "..." and raw strings R"d(...)d", quotes and prefix included
  Char,          // '...'
  Preprocessor,  // a # line, with its \ continuations (comments inside it are still comments;
                 // literals inside it, as in #include "a.h", are Preprocessor too). The newline
                 // that ends a directive or a line comment is Code.
};

struct LineCol {
  int line = 1;  // 1-based
  int col = 1;   // 1-based, in bytes
};

class SourceText {
 public:
  SourceText(std::string path, std::string bytes);

  const std::string& path() const { return m_path; }
  const std::string& bytes() const { return m_bytes; }
  std::size_t size() const { return m_bytes.size(); }
  ByteKind kind(std::size_t offset) const { return m_mask[offset]; }
  const std::vector<ByteKind>& mask() const { return m_mask; }
  bool is_code(std::size_t offset) const { return m_mask[offset] == ByteKind::Code; }

  // Same length as bytes(), offsets identical. Code bytes are kept; every other byte becomes a
  // space, except newlines, which are kept, so regexes over the view never match inside comments,
  // strings or preprocessor lines. String/char literals keep their quote characters.
  const std::string& code_view() const { return m_code_view; }
  // Like code_view() but preprocessor lines are kept (for rules that opt in to them).
  const std::string& code_and_preprocessor_view() const { return m_code_pp_view; }

  // Offsets past the end are clamped to size(); line_col(size()) is the position after the last
  // byte. Spliced lines (backslash-newline) count as separate lines, as editors show them.
  LineCol line_col(std::size_t offset) const;
  // Number of '\n' + 1: an empty file has one (empty) line, "a\n" has two.
  std::size_t line_count() const { return m_line_starts.size(); }

  // True when a block comment or raw string never ends, or a string / char literal meets an
  // unescaped newline (the literal then stops there, so one stray quote cannot hide the rest of
  // the file). Directives are exempt (#error don't). The offset is that of the first one.
  bool has_unterminated_literal() const { return m_unterminated.has_value; }
  std::size_t unterminated_offset() const { return m_unterminated.offset; }

 private:
  struct Unterminated {
    bool has_value = false;
    std::size_t offset = 0;
  };
  std::string m_path;
  std::string m_bytes;
  std::vector<ByteKind> m_mask;
  std::vector<std::size_t> m_line_starts;
  std::string m_code_view;
  std::string m_code_pp_view;
  Unterminated m_unterminated;
};

}  // namespace gc2cl
