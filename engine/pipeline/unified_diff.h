// Unified diff of two texts by lines (Myers' O(ND) algorithm in linear space), in the format
// `patch -p1` and `git apply` read: `--- a/OLD` / `+++ b/NEW`, hunks with 3 lines of context,
// "\ No newline at end of file" where a text does not end in '\n'.
#pragma once
#include <string>

namespace gc2cl {

// "" when the texts are equal.
std::string unified_diff(const std::string& old_text, const std::string& new_text,
                         const std::string& old_label, const std::string& new_label,
                         int context = 3);

}  // namespace gc2cl
