// SourceText: one linear pass over the bytes builds the mask, the two views and the line index.
#include "source_text.h"

#include <algorithm>
#include <cstring>

namespace gc2cl {

namespace {

bool is_ident_char(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

bool is_digit(unsigned char c) { return c >= '0' && c <= '9'; }

// Whitespace that keeps a line's start (a directive's '#' may still follow).
bool is_blank(unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// The bytes that can change the scanner's state from code: a newline, a backslash (splice), the
// start of a comment, a quote, a directive's '#'.
bool is_scanner_special(unsigned char c) {
  return c == '\n' || c == '\\' || c == '/' || c == '"' || c == '\'' || c == '#';
}

// is_scanner_special as a table: the code state's skip loop tests one byte per load.
struct SpecialTable {
  bool special[256] = {};
  SpecialTable() {
    for (int c = 0; c < 256; ++c) special[c] = is_scanner_special(static_cast<unsigned char>(c));
  }
};
const SpecialTable kSpecial;

// A backslash that splices lines: `\` followed by "\n" or "\r\n". Returns the number of bytes
// after the backslash that belong to the splice (1 or 2), 0 when it is not a splice.
std::size_t splice_length(const std::string& b, std::size_t backslash) {
  std::size_t n = b.size();
  if (backslash + 1 < n && b[backslash + 1] == '\n') return 1;
  if (backslash + 2 < n && b[backslash + 1] == '\r' && b[backslash + 2] == '\n') return 2;
  return 0;
}

// Length of the encoding prefix (u8, u, U, L, and the raw R forms) that ends right before the
// quote at `quote`, given that the identifier-ish run in code started at `run_start`.
// Returns 0 when the run is not exactly a literal prefix (e.g. `FOO"x"` or `x"`).
struct Prefix {
  std::size_t length = 0;
  bool raw = false;
};

Prefix literal_prefix(const std::string& b, std::size_t run_start, std::size_t quote) {
  Prefix p;
  if (run_start >= quote) return p;
  std::size_t len = quote - run_start;
  if (len > 3) return p;
  std::string s = b.substr(run_start, len);
  if (s == "R" || s == "u8R" || s == "uR" || s == "UR" || s == "LR") {
    p.length = len;
    p.raw = true;
  } else if (s == "u8" || s == "u" || s == "U" || s == "L") {
    p.length = len;
  }
  return p;
}

}  // namespace

SourceText::SourceText(std::string path, std::string bytes)
    : m_path(std::move(path)), m_bytes(std::move(bytes)) {
  const std::string& b = m_bytes;
  const std::size_t n = b.size();
  m_mask.assign(n, ByteKind::Code);
  m_line_starts.reserve(n / 32 + 1);
  m_line_starts.push_back(0);

  enum class State { Code, LineComment, BlockComment, String, RawString, Char };
  State state = State::Code;
  bool in_pp = false;          // inside a preprocessor directive (a logical line)
  bool at_line_start = true;   // only whitespace seen since the last newline (in code)
  std::size_t literal_start = 0;
  std::size_t run_start = 0;   // start of the current identifier/number run in code, or npos
  bool in_run = false;
  std::string raw_delim;       // `)delim"` that closes the current raw string
  std::vector<std::size_t> keep;  // literal bytes the views keep: the quotes

  auto record_unterminated = [&](std::size_t offset) {
    if (!m_unterminated.has_value) {
      m_unterminated.has_value = true;
      m_unterminated.offset = offset;
    }
  };
  // Kind a code byte gets: Code, or Preprocessor inside a directive.
  auto code_kind = [&]() { return in_pp ? ByteKind::Preprocessor : ByteKind::Code; };
  // Literals inside a directive (#include "x.h", #define S "..") are part of the directive.
  auto string_kind = [&]() { return in_pp ? ByteKind::Preprocessor : ByteKind::String; };
  auto char_kind = [&]() { return in_pp ? ByteKind::Preprocessor : ByteKind::Char; };

  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = static_cast<unsigned char>(b[i]);
    switch (state) {
      case State::Code: {
        if (!in_pp && !kSpecial.special[c]) {
          // The common case, a run of identifiers, numbers, punctuation and blanks outside a
          // directive: nothing opens or ends there and the mask is already Code. Skip to the next
          // byte that can change the state; then only the line-start flag and the identifier run
          // that ends the stretch (a literal's encoding prefix) matter.
          std::size_t j = i + 1;
          while (j < n && !kSpecial.special[static_cast<unsigned char>(b[j])]) ++j;
          for (std::size_t q = i; at_line_start && q < j; ++q)
            if (!is_blank(static_cast<unsigned char>(b[q]))) at_line_start = false;
          if (is_ident_char(static_cast<unsigned char>(b[j - 1]))) {
            std::size_t start = j - 1;
            while (start > i && is_ident_char(static_cast<unsigned char>(b[start - 1]))) --start;
            if (!(in_run && start == i)) run_start = start;  // else the run began before i
            in_run = true;
          } else {
            in_run = false;
          }
          i = j;
          continue;
        }
        if (c == '\n') {
          // An unspliced newline ends a directive; the newline itself is plain code.
          in_pp = false;
          at_line_start = true;
          in_run = false;
          m_mask[i] = ByteKind::Code;
          ++i;
          continue;
        }
        if (c == '\\') {
          std::size_t splice = splice_length(b, i);
          if (splice > 0) {
            // A spliced line continues whatever was there (a directive, a token run).
            ByteKind k = code_kind();
            for (std::size_t j = 0; j <= splice; ++j) m_mask[i + j] = k;
            i += splice + 1;
            continue;
          }
        }
        if (c == '/' && i + 1 < n && b[i + 1] == '/') {
          state = State::LineComment;
          m_mask[i] = m_mask[i + 1] = ByteKind::LineComment;
          in_run = false;
          at_line_start = false;
          i += 2;
          continue;
        }
        if (c == '/' && i + 1 < n && b[i + 1] == '*') {
          state = State::BlockComment;
          literal_start = i;
          m_mask[i] = m_mask[i + 1] = ByteKind::BlockComment;
          in_run = false;
          i += 2;
          continue;
        }
        if (c == '"') {
          Prefix p = in_run ? literal_prefix(b, run_start, i) : Prefix{};
          literal_start = i - p.length;
          ByteKind k = string_kind();
          for (std::size_t j = literal_start; j <= i; ++j) m_mask[j] = k;
          keep.push_back(i);
          in_run = false;
          at_line_start = false;
          if (p.raw) {
            // R"delim( ... )delim": the delimiter is at most 16 chars and has no space, '(' ,')'
            // or backslash. An invalid one falls back to an ordinary string.
            std::size_t j = i + 1;
            while (j < n && j - (i + 1) <= 16 && b[j] != '(' && b[j] != ')' && b[j] != '\\' &&
                   b[j] != ' ' && b[j] != '"' && b[j] != '\n' && b[j] != '\t')
              ++j;
            if (j < n && b[j] == '(' && j - (i + 1) <= 16) {
              raw_delim = ")" + b.substr(i + 1, j - (i + 1)) + "\"";
              for (std::size_t q = i + 1; q <= j; ++q) m_mask[q] = k;
              state = State::RawString;
              i = j + 1;
              continue;
            }
          }
          state = State::String;
          ++i;
          continue;
        }
        if (c == '\'') {
          // A digit separator (1'000'000) is part of a number, not a char literal.
          if (in_run && is_digit(static_cast<unsigned char>(b[run_start])) && i + 1 < n &&
              is_ident_char(static_cast<unsigned char>(b[i + 1]))) {
            m_mask[i] = code_kind();
            ++i;
            continue;
          }
          Prefix p = in_run ? literal_prefix(b, run_start, i) : Prefix{};
          if (p.raw) p.length = 0;  // R'x' is not a thing: R is an identifier
          literal_start = i - p.length;
          ByteKind k = char_kind();
          for (std::size_t j = literal_start; j <= i; ++j) m_mask[j] = k;
          keep.push_back(i);
          in_run = false;
          at_line_start = false;
          state = State::Char;
          ++i;
          continue;
        }
        if (c == '#' && at_line_start && !in_pp) in_pp = true;
        if (!is_blank(c)) at_line_start = false;
        if (is_ident_char(c)) {
          if (!in_run) {
            in_run = true;
            run_start = i;
          }
        } else {
          in_run = false;
        }
        m_mask[i] = code_kind();
        ++i;
        continue;
      }
      case State::LineComment: {
        // Jump to the line's end when no backslash splices it to the next: comment bodies (GPU
        // Coder's function headers) need no per-byte decisions.
        if (const void* nl = std::memchr(b.data() + i, '\n', n - i); nl != nullptr) {
          const std::size_t e = static_cast<std::size_t>(static_cast<const char*>(nl) - b.data());
          const bool spliced = (e > i && b[e - 1] == '\\') || (e > i + 1 && b[e - 1] == '\r' && b[e - 2] == '\\');
          if (!spliced && e > i) {
            std::memset(m_mask.data() + i, static_cast<int>(ByteKind::LineComment), e - i);
            i = e;
            continue;
          }
        }
        if (c == '\n') {
          // The newline ends the comment (and a directive the comment sat in).
          state = State::Code;
          continue;  // reprocess as code
        }
        if (c == '\\') {
          std::size_t splice = splice_length(b, i);
          if (splice > 0) {
            for (std::size_t j = 0; j <= splice; ++j) m_mask[i + j] = ByteKind::LineComment;
            i += splice + 1;
            continue;
          }
        }
        m_mask[i] = ByteKind::LineComment;
        ++i;
        continue;
      }
      case State::BlockComment: {
        // Jump from '*' to '*': comment bodies are long and need no per-byte decisions.
        const void* star = std::memchr(b.data() + i, '*', n - i);
        std::size_t s = star ? static_cast<std::size_t>(static_cast<const char*>(star) - b.data()) : n;
        std::memset(m_mask.data() + i, static_cast<int>(ByteKind::BlockComment), s - i);
        i = s;
        if (i >= n) continue;
        m_mask[i] = ByteKind::BlockComment;
        if (i + 1 < n && b[i + 1] == '/') {
          m_mask[i + 1] = ByteKind::BlockComment;
          state = State::Code;
          i += 2;
          continue;
        }
        ++i;
        continue;
      }
      case State::String:
      case State::Char: {
        const char quote = state == State::String ? '"' : '\'';
        ByteKind k = state == State::String ? string_kind() : char_kind();
        if (c == '\n') {
          // An unescaped newline ends the literal: resynchronise on the next line rather than
          // swallowing the rest of the file. Directives (#error don't) are allowed this.
          if (!in_pp) record_unterminated(literal_start);
          state = State::Code;
          continue;  // reprocess the newline as code
        }
        m_mask[i] = k;
        if (c == '\\' && i + 1 < n) {
          std::size_t splice = splice_length(b, i);
          if (splice > 0) {
            for (std::size_t j = 1; j <= splice; ++j) m_mask[i + j] = k;
            i += splice + 1;
            continue;
          }
          m_mask[i + 1] = k;
          i += 2;
          continue;
        }
        if (c == static_cast<unsigned char>(quote)) {
          keep.push_back(i);
          state = State::Code;
        }
        ++i;
        continue;
      }
      case State::RawString: {
        ByteKind k = string_kind();
        m_mask[i] = k;
        if (c == ')' && b.compare(i, raw_delim.size(), raw_delim) == 0) {
          for (std::size_t j = 0; j < raw_delim.size(); ++j) m_mask[i + j] = k;
          keep.push_back(i + raw_delim.size() - 1);
          i += raw_delim.size();
          state = State::Code;
          continue;
        }
        ++i;
        continue;
      }
    }
  }
  if (state == State::BlockComment || state == State::RawString ||
      ((state == State::String || state == State::Char) && !in_pp))
    record_unterminated(literal_start);

  // Views: literals keep their opening and closing quote characters (recorded in `keep` during
  // the pass) so a rule can still see that a literal is there; everything else that is not code,
  // encoding prefixes and raw-string delimiters included, becomes a space, newlines excepted.
  // Run by run: code is skipped a word at a time (Code is 0), a run of one other kind is blanked
  // with memset and its newlines put back.
  m_code_view = b;
  m_code_pp_view = b;
  static_assert(static_cast<int>(ByteKind::Code) == 0, "the skip below reads Code as zero bytes");
  const ByteKind* mask = m_mask.data();
  std::size_t j = 0;
  while (j < n) {
    std::uint64_t word;
    while (j + 8 <= n && (std::memcpy(&word, mask + j, 8), word == 0)) j += 8;
    while (j < n && mask[j] == ByteKind::Code) ++j;
    if (j >= n) break;
    const ByteKind k = mask[j];
    std::size_t e = j + 1;
    while (e < n && mask[e] == k) ++e;
    const bool pp_too = k != ByteKind::Preprocessor;
    std::memset(&m_code_view[j], ' ', e - j);
    if (pp_too) std::memset(&m_code_pp_view[j], ' ', e - j);
    for (const char* nl = static_cast<const char*>(std::memchr(b.data() + j, '\n', e - j)); nl != nullptr;
         nl = static_cast<const char*>(std::memchr(nl + 1, '\n', static_cast<std::size_t>(b.data() + e - nl - 1)))) {
      const std::size_t at = static_cast<std::size_t>(nl - b.data());
      m_code_view[at] = '\n';
      if (pp_too) m_code_pp_view[at] = '\n';
    }
    j = e;
  }
  for (std::size_t at : keep) {
    if (m_mask[at] == ByteKind::String || m_mask[at] == ByteKind::Char) {
      m_code_view[at] = b[at];
      m_code_pp_view[at] = b[at];
    }
  }

  // Line index: a separate memchr-speed pass keeps the state machine free of bookkeeping.
  const char* data = b.data();
  const char* p = data;
  const char* end = data + n;
  while (p < end) {
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    if (nl == nullptr) break;
    p = static_cast<const char*>(nl) + 1;
    m_line_starts.push_back(static_cast<std::size_t>(p - data));
  }
}

LineCol SourceText::line_col(std::size_t offset) const {
  if (offset > m_bytes.size()) offset = m_bytes.size();
  auto it = std::upper_bound(m_line_starts.begin(), m_line_starts.end(), offset);
  std::size_t line_index = static_cast<std::size_t>(it - m_line_starts.begin()) - 1;
  LineCol lc;
  lc.line = static_cast<int>(line_index + 1);
  lc.col = static_cast<int>(offset - m_line_starts[line_index] + 1);
  return lc;
}

}  // namespace gc2cl
