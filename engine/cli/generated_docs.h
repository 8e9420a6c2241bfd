// The shell completions and the man page, made from the CLI11 definitions of every visible
// command (so they cannot drift from --help); the build writes them with `gc2cl __completion
// bash|zsh` and `gc2cl __man`.
#pragma once
#include <CLI/CLI.hpp>

#include <string>

namespace gc2cl::cli {

std::string bash_completion(const CLI::App& root);
std::string zsh_completion(const CLI::App& root);
std::string man_page(const CLI::App& root);

// The visible subcommands, in definition order (hidden ones have an empty group).
std::vector<const CLI::App*> visible_commands(const CLI::App& root);
// "{a,b,c}" type names -> {a, b, c}; {} for any other.
std::vector<std::string> choices_of(const CLI::Option& option);
// Whether an option's value (or a positional) is a file or folder to complete.
bool takes_path(const CLI::Option& option);
bool takes_dir(const CLI::Option& option);

}  // namespace gc2cl::cli
