// Presentation of `gc2cl diff` output: each hunk header annotated with the rule ids whose edits
// it shows, and ANSI colour for terminals only. The annotated text stays a valid unified diff
// (`git apply`, patchutils): the annotation sits after the second "@@", where a section heading goes.
#pragma once
#include <string>

#include "review/review_input.h"

namespace gc2cl {

// `@@ -3,4 +3,6 @@ f()` becomes `@@ -3,4 +3,6 @@ [rules: generator/launch, gpucoder/sync] f()` for the rules
// whose provenance touches the hunk's removed (original side) or added (output side) lines, sorted;
// `[rules: (unattributed)]` when none does. Files are found by the a/ and b/ paths of the
// `---`/`+++` lines (relative to the export and the out-dir). Lines that are not hunk headers are
// copied unchanged.
std::string annotate_diff_hunks(const std::string& diff, const ReviewInput& input);

enum class ColorMode { Plain, Ansi };

// Ansi only when `fd` is a terminal, TERM is not "dumb" and NO_COLOR is unset: never in files.
ColorMode color_mode_for(int fd);

// Colours a unified diff (headers bold, hunks cyan, rule annotations yellow, - red, + green);
// returns `diff` unchanged for ColorMode::Plain.
std::string colorize_diff(const std::string& diff, ColorMode mode);

}  // namespace gc2cl
