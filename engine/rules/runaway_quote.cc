#include "rules/runaway_quote.h"

#include <cctype>

namespace gc2cl {
namespace {

// `  key:` / `  - key:` followed by a space or the line end; returns the key or "".
std::string key_of_line(const std::string& text, std::size_t begin, std::size_t end) {
  std::size_t p = begin;
  while (p < end && (text[p] == ' ' || text[p] == '\t')) ++p;
  if (p + 1 < end && text[p] == '-' && text[p + 1] == ' ') {
    p += 2;
    while (p < end && text[p] == ' ') ++p;
  }
  const std::size_t key_begin = p;
  while (p < end && (std::isalnum(static_cast<unsigned char>(text[p])) || text[p] == '_')) ++p;
  if (p == key_begin || p >= end || text[p] != ':') return "";
  if (p + 1 < end && text[p + 1] != ' ' && text[p + 1] != '\t' && text[p + 1] != '\r') return "";
  return text.substr(key_begin, p - key_begin);
}

int line_at(const std::string& text, std::size_t pos) {
  int line = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

}  // namespace

RunawayQuote find_runaway_quote(const std::string& text, std::size_t quote_pos) {
  RunawayQuote r;
  if (quote_pos >= text.size() || (text[quote_pos] != '"' && text[quote_pos] != '\'')) return r;
  const char q = text[quote_pos];
  std::size_t close = std::string::npos;
  for (std::size_t i = quote_pos + 1; i < text.size(); ++i) {
    if (q == '"' && text[i] == '\\') {
      ++i;  // the escaped character
      continue;
    }
    if (text[i] != q) continue;
    if (q == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
      ++i;  // '' is an escaped quote
      continue;
    }
    close = i;
    break;
  }
  // Every line the scalar runs into, up to (and including) the one it closes on.
  std::size_t line_begin = text.find('\n', quote_pos);
  const std::size_t last = close == std::string::npos ? text.size() : close;
  while (line_begin != std::string::npos && line_begin < last) {
    ++line_begin;
    std::size_t line_end = text.find('\n', line_begin);
    if (line_end == std::string::npos) line_end = text.size();
    const std::string key = key_of_line(text, line_begin, std::min(line_end, last));
    if (!key.empty()) {
      r.found = true;
      r.swallowed_line = line_at(text, line_begin);
      r.swallowed_key = key;
      return r;
    }
    line_begin = line_end < text.size() ? line_end : std::string::npos;
  }
  if (close == std::string::npos) r.found = true;  // runs to the end of the file
  return r;
}

}  // namespace gc2cl
