// The `gc2cl` command line on CLI11: every subcommand with its typed options and its own --help,
// `gc2cl help COMMAND`, and the hidden `__completion bash|zsh` and `__man` the build runs to write
// the shell completions and the man page from the same definitions. main.cc only calls run_cli.
#pragma once

namespace gc2cl::cli {

// Parses argv, runs the command, returns the exit code (translate.h's k_exit_*).
int run_cli(int argc, char** argv);

}  // namespace gc2cl::cli
