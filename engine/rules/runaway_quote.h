// yaml-cpp 0.7 accepts a quoted scalar whose closing quote is missing: it folds the following lines,
// keys included, into the string, and the loader then reports misleading "missing key" errors. This
// finds such a scalar from its opening quote in the raw text, so the error can name the real cause.
#pragma once
#include <cstddef>
#include <string>

namespace gc2cl {

struct RunawayQuote {
  bool found = false;
  int swallowed_line = 0;     // 1-based line of the first `key:` line inside the string (0: at EOF)
  std::string swallowed_key;  // that key
};

// `quote_pos`: offset of a '"' or '\'' opening a flow scalar in `text`. Found when the scalar never
// closes, or closes on a later line after swallowing a line that reads like a mapping key
// (`  key: ...` or `  - key: ...`). A legitimately multi-line quoted string without such a line
// is not reported.
RunawayQuote find_runaway_quote(const std::string& text, std::size_t quote_pos);

}  // namespace gc2cl
