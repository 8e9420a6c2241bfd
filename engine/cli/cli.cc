#include "cli/cli.h"

#include <iostream>

#include "cli/command.h"

namespace gc2cl::cli {
namespace {

const char* k_footer =
    "Run 'gc2cl help COMMAND' (or 'gc2cl COMMAND --help') for a command's options.\n"
    "\n"
    "Exit codes: 0 ok, 1 usage, 2 invalid ruleset/target/input/--device or refused out-dir,\n"
    "  3 --strict and unsupported constructs or leftovers remain, --check found build errors\n"
    "  or no OpenCL platform, or verify found a mismatch; 4 write failure.\n"
    "The rule language and report format: rulesets/README.md";

// The subcommand the parse ended in (the root when none).
const CLI::App* selected(const CLI::App& root) {
  const CLI::App* app = &root;
  while (!app->get_subcommands().empty()) app = app->get_subcommands().front();
  return app;
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App root{"gc2cl retargets MathWorks GPU Coder CUDA exports to OpenCL.", "gc2cl"};
  root.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  root.get_formatter()->column_width(34);
  root.require_subcommand(0, 1);  // also: an EXPORT named like a command stays an EXPORT
  root.allow_extras();
  root.footer(k_footer);
  bool version = false;
  root.add_flag("--version", version, "Print gc2cl's version");
  Actions actions;
  add_translate_commands(root, &actions);
  add_verify_command(root, &actions);
  add_tool_commands(root, &actions);
  add_meta_commands(root, &actions);
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << root.help();
    return k_exit_ok;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << root.help("", CLI::AppFormatMode::All);
    return k_exit_ok;
  } catch (const CLI::ParseError& e) {
    return usage_error(*selected(root), e.what());
  }
  if (version) {
    std::cout << "gc2cl " << gc2cl_version() << "\n";
    return k_exit_ok;
  }
  if (!root.remaining().empty()) {
    const std::string first = root.remaining().front();
    if (first.size() > 1 && first[0] == '-') return usage_error(root, "unknown option '" + first + "'");
    return usage_error(root, "unknown command '" + first + "'");
  }
  const CLI::App* command = selected(root);
  if (command == &root) {
    std::cerr << "gc2cl: no command given\n\n" << root.help();
    return k_exit_usage;
  }
  const auto action = actions.find(command);
  if (action == actions.end()) return usage_error(*command, "internal error: no action");
  return action->second();
}

CLI::App* add_command(CLI::App& root, const std::string& name, const std::string& description) {
  CLI::App* app = root.add_subcommand(name, description);
  app->allow_extras();
  return app;
}

int usage_error(const CLI::App& command, const std::string& message) {
  const CLI::App* parent = command.get_parent();
  const std::string name = parent == nullptr ? "" : command.get_name();
  std::cerr << "gc2cl: " << (name.empty() ? "" : name + ": ") << message << "\n"
            << "run 'gc2cl " << (name.empty() ? "--help" : "help " + name) << "' for "
            << (name.empty() ? "the commands" : "its options") << "\n";
  return k_exit_usage;
}

int leftover_error(const CLI::App& command, const std::string& too_many) {
  for (const std::string& a : command.remaining()) {
    if (a.size() > 1 && a[0] == '-') return usage_error(command, "unknown option '" + a + "'");
  }
  if (!command.remaining().empty()) return usage_error(command, too_many);
  return 0;
}

int finish(const CommandResult& result) {
  for (const Diagnostic& d : result.diagnostics) std::cerr << format_diagnostic(d) << "\n";
  std::cout << result.out << std::flush;
  return result.exit_code;
}

}  // namespace gc2cl::cli
