#include "translate/code_search.h"

#include <cctype>
#include <string_view>

namespace gc2cl {

bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

std::vector<std::size_t> find_identifier(const std::string& code, Span within,
                                         const std::string& word) {
  std::vector<std::size_t> hits;
  if (word.empty()) return hits;
  const std::size_t end = std::min(within.end, code.size());
  // Searched within the span only: a span of a few lines in a large TU must not cost a scan to
  // the TU's end for each call (export 28: 84% of a run went there).
  const std::string_view in(code.data(), end);
  std::size_t pos = within.begin;
  while (pos < end) {
    pos = in.find(word, pos);
    if (pos == std::string_view::npos) break;
    const bool left_ok = pos == 0 || !is_ident_char(code[pos - 1]);
    const bool right_ok = pos + word.size() >= code.size() || !is_ident_char(code[pos + word.size()]);
    if (left_ok && right_ok) hits.push_back(pos);
    pos += word.size();
  }
  return hits;
}

std::size_t skip_space(const std::string& code, std::size_t pos) {
  while (pos < code.size() && std::isspace(static_cast<unsigned char>(code[pos])) != 0) ++pos;
  return pos;
}

bool calls_function(const std::string& code, Span within, const std::string& word) {
  for (std::size_t hit : find_identifier(code, within, word)) {
    const std::size_t next = skip_space(code, hit + word.size());
    if (next < within.end && code[next] == '(') return true;
  }
  return false;
}

std::size_t matching_bracket(const std::string& code, std::size_t open, std::size_t end,
                             char open_ch, char close_ch) {
  int depth = 0;
  for (std::size_t i = open; i < end && i < code.size(); ++i) {
    if (code[i] == open_ch) ++depth;
    if (code[i] == close_ch && --depth == 0) return i;
  }
  return std::string::npos;
}

std::vector<std::size_t> call_closing_parens(const std::string& code, Span within,
                                             const std::string& word) {
  std::vector<std::size_t> closes;
  for (std::size_t hit : find_identifier(code, within, word)) {
    const std::size_t open = skip_space(code, hit + word.size());
    if (open >= within.end || code[open] != '(') continue;
    const std::size_t close = matching_bracket(code, open, within.end);
    if (close != std::string::npos) closes.push_back(close);
  }
  return closes;
}

std::string line_indent(const std::string& bytes, std::size_t offset) {
  std::size_t start = offset;
  while (start > 0 && bytes[start - 1] != '\n') --start;
  std::size_t end = start;
  while (end < bytes.size() && (bytes[end] == ' ' || bytes[end] == '\t')) ++end;
  return bytes.substr(start, end - start);
}

int count_newlines(const std::string& bytes, Span span) {
  int n = 0;
  for (std::size_t i = span.begin; i < span.end && i < bytes.size(); ++i)
    if (bytes[i] == '\n') ++n;
  return n;
}

std::string normalise_space(const std::string& text) {
  std::string out;
  bool pending_space = false;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out.push_back(' ');
    pending_space = false;
    out.push_back(c);
  }
  return out;
}

}  // namespace gc2cl
