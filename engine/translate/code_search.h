// Small searches over a code view (comments, strings and preprocessor lines blanked) that the
// generators share: whole-identifier occurrences, calls, member accesses and line/indent helpers.
#pragma once
#include <string>
#include <vector>

#include "span.h"

namespace gc2cl {

bool is_ident_char(char c);

// Offsets of every whole-identifier occurrence of `word` inside `within`.
std::vector<std::size_t> find_identifier(const std::string& code, Span within,
                                         const std::string& word);

// True when `word` followed by optional whitespace and '(' occurs inside `within`.
bool calls_function(const std::string& code, Span within, const std::string& word);

// Offset of the bracket closing the one at `open` (`open_ch` .. `close_ch`, nested ones counted),
// searching before `end`; npos when it does not close there.
std::size_t matching_bracket(const std::string& code, std::size_t open, std::size_t end,
                             char open_ch = '(', char close_ch = ')');

// For each call `word(...)` inside `within`: the offset of its closing ')'.
std::vector<std::size_t> call_closing_parens(const std::string& code, Span within,
                                             const std::string& word);

// Offset of the first non-space byte at or after `pos` (code.size() when none).
std::size_t skip_space(const std::string& code, std::size_t pos);

// The leading whitespace of the line holding `offset`.
std::string line_indent(const std::string& bytes, std::size_t offset);

// Number of '\n' bytes in [span.begin, span.end).
int count_newlines(const std::string& bytes, Span span);

// Whitespace-normalised text: runs of whitespace become one space, trimmed.
std::string normalise_space(const std::string& text);

}  // namespace gc2cl
