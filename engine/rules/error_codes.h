// The stable diagnostic codes the rule engine and pipeline emit (documented in rulesets/README.md,
// "Diagnostic codes"). One place, so a code is never reused for two meanings.
#pragma once

namespace gc2cl::codes {

// Ruleset loading (exit code 2).
inline constexpr const char* k_ruleset_io = "GC2CL-E001";        // file/folder cannot be read
inline constexpr const char* k_yaml_syntax = "GC2CL-E002";
inline constexpr const char* k_unknown_key = "GC2CL-E003";
inline constexpr const char* k_bad_shape = "GC2CL-E004";         // missing key / wrong YAML type
inline constexpr const char* k_bad_value = "GC2CL-E005";         // scope, status, severity, id...
inline constexpr const char* k_undeclared_phase = "GC2CL-E006";
inline constexpr const char* k_duplicate_id = "GC2CL-E007";
inline constexpr const char* k_bad_regex = "GC2CL-E008";
inline constexpr const char* k_bad_hole = "GC2CL-E009";
inline constexpr const char* k_bad_template = "GC2CL-E010";
inline constexpr const char* k_report_without_message = "GC2CL-E011";

// Input and output (exit codes 2 and 4).
inline constexpr const char* k_input = "GC2CL-E020";             // export missing / unreadable
inline constexpr const char* k_out_refused = "GC2CL-E021";
inline constexpr const char* k_write_failed = "GC2CL-E022";
inline constexpr const char* k_own_output = "GC2CL-E023";        // input is gc2cl output

// gc2cl verify (exit code 3 unless the input itself is invalid).
inline constexpr const char* k_verify_no_entry = "GC2CL-E070";     // no (or no such) entry point
inline constexpr const char* k_verify_reference = "GC2CL-E071";    // the reference does not build
inline constexpr const char* k_verify_translated = "GC2CL-E072";   // the translation does not build
inline constexpr const char* k_verify_run = "GC2CL-E073";          // a harness does not build or link
inline constexpr const char* k_verify_unsupported = "GC2CL-W074";  // an entry point verify cannot drive
inline constexpr const char* k_target = "GC2CL-E024";            // target profile not found
inline constexpr const char* k_symlink = "GC2CL-W025";           // symlink in the export, skipped
inline constexpr const char* k_ptx_blob = "GC2CL-W026";          // precompiled PTX, unsupported
inline constexpr const char* k_unterminated = "GC2CL-W027";      // unterminated comment/literal

// Rule application (exit code 2).
inline constexpr const char* k_overlap = "GC2CL-E040";
inline constexpr const char* k_repeat_limit = "GC2CL-E041";
inline constexpr const char* k_unmapped = "GC2CL-E042";
inline constexpr const char* k_example_failed = "GC2CL-E043";
inline constexpr const char* k_no_examples = "GC2CL-E044";
inline constexpr const char* k_output_limit = "GC2CL-E045";  // a rule multiplies the text

// translate --check (exit code 3).
inline constexpr const char* k_cl_build_failed = "GC2CL-E060";     // an emitted .cl does not build
inline constexpr const char* k_cpp_compile_failed = "GC2CL-E061";  // an emitted .cpp does not compile
inline constexpr const char* k_check_skipped = "GC2CL-W062";       // no OpenCL device / compiler
inline constexpr const char* k_check_no_platform = "GC2CL-E064";   // --check and no OpenCL platform
inline constexpr const char* k_runtime_replaced = "GC2CL-N065";    // MathWorks runtime file replaced
inline constexpr const char* k_runtime_unsupported = "GC2CL-W066"; // MathWorks runtime library not mapped
inline constexpr const char* k_host_needs_sdk = "GC2CL-N063";      // host TUs need MATLAB/SDK headers
inline constexpr const char* k_device_unmatched = "GC2CL-E067";    // --device names no OpenCL device (exit 2)

// Findings.
inline constexpr const char* k_report_rule_default = "GC2CL-W100";
inline constexpr const char* k_leftover_device = "GC2CL-W301";
inline constexpr const char* k_leftover_host = "GC2CL-W302";

}  // namespace gc2cl::codes
