// What the command files share: each adds its subcommands to the root App and registers what they
// run once parsed; option helpers that give every command the same spellings and messages.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "pipeline/translate.h"

namespace gc2cl::cli {

// Runs a parsed subcommand; returns the exit code.
using Action = std::function<int()>;
using Actions = std::map<const CLI::App*, Action>;

void add_translate_commands(CLI::App& root, Actions* actions);  // translate, scan, diff, review
void add_verify_command(CLI::App& root, Actions* actions);
void add_tool_commands(CLI::App& root, Actions* actions);       // rules, cache, doctor
void add_meta_commands(CLI::App& root, Actions* actions);       // help, __completion, __man

// A new subcommand with gc2cl's conventions (unknown arguments kept for usage_error's wording).
CLI::App* add_command(CLI::App& root, const std::string& name, const std::string& description);

// "gc2cl COMMAND: MESSAGE" and where its options are described; returns k_exit_usage.
int usage_error(const CLI::App& command, const std::string& message);
// An unknown option or a surplus argument left by the parse, as a usage error; 0 when none.
int leftover_error(const CLI::App& command, const std::string& too_many);

// Prints a library call's diagnostics (stderr) and output (stdout); returns its exit code.
int finish(const CommandResult& result);

// --ruleset DIR and --extra-rules DIR... (repeatable).
void add_ruleset_options(CLI::App* app, RulesetChoice* rules);
// --target NAME|FILE.
void add_target_option(CLI::App* app, std::string* target);
// --device SELECTOR.
CLI::Option* add_device_option(CLI::App* app, std::string* device);

// Validators whose messages name the allowed values: an integer in [min, max], a real number in
// [min, max] (or (min, max) when `open`).
CLI::Validator integer_in(unsigned long long min, unsigned long long max, const std::string& note = "");
CLI::Validator real_in(double min, double max, bool open, const std::string& what);

}  // namespace gc2cl::cli
