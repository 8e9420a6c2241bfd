// The review page's "Verify" section: what `gc2cl verify` found (verify-report.json), per entry
// point its status and runs, and for each differing output the first difference and the kernels
// that wrote it, so a reviewer sees whether the translation computes what the CUDA computed.
#pragma once
#include <string>

namespace gc2cl {

// HTML for the section; a malformed report gives a section that says so, never an exception.
std::string render_verify_section(const std::string& verify_report_json);

}  // namespace gc2cl
