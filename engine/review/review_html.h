// The HTML review page: one self-contained file (inline CSS and a few lines of JS, nothing fetched)
// showing each source file beside what it became, every changed span linked to the rule that made
// it, diagnostics with jump links, and a summary. Output depends only on the input (no clock).
#pragma once
#include <string>

#include "review/review_input.h"

namespace gc2cl {

std::string render_review_html(const ReviewInput& input);

// Escapes text for HTML element content and attribute values: & < > " ' and bytes that are not
// valid UTF-8 (each becomes U+FFFD), so any input bytes give a well-formed page.
std::string html_escape(const std::string& text);

}  // namespace gc2cl
