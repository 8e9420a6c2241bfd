// help COMMAND, and the hidden commands the build runs: __completion bash|zsh, __man.
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/generated_docs.h"
#include "pipeline/out_dir.h"

namespace gc2cl::cli {
namespace {

// Prints `text`, or writes it to `path` (what the build's custom commands use).
int emit(const std::string& text, const std::string& path) {
  if (path.empty()) {
    std::cout << text;
    return k_exit_ok;
  }
  const std::string error = write_file_atomically(path, text);
  if (error.empty()) return k_exit_ok;
  std::cerr << "gc2cl: " << path << ": " << error << "\n";
  return k_exit_write;
}

}  // namespace

void add_meta_commands(CLI::App& root, Actions* actions) {
  CLI::App* help = add_command(root, "help", "Show a command's options (or the commands)");
  auto topic = std::make_shared<std::string>();
  help->add_option("COMMAND", *topic, "The command")->type_name("COMMAND");
  const CLI::App* root_app = &root;
  (*actions)[help] = [help, topic, root_app] {
    if (int rc = leftover_error(*help, "help takes one COMMAND")) return rc;
    if (topic->empty()) {
      std::cout << root_app->get_formatter()->make_help(root_app, "gc2cl", CLI::AppFormatMode::Normal);
      return k_exit_ok;
    }
    for (const CLI::App* c : visible_commands(*root_app)) {
      if (c->get_name() == *topic) {
        std::cout << c->help("gc2cl");
        return k_exit_ok;
      }
    }
    return usage_error(*help, "unknown command '" + *topic + "'");
  };

  CLI::App* completion = add_command(root, "__completion", "Print the bash or zsh completion script");
  completion->group("");
  auto shell = std::make_shared<std::string>();
  auto completion_out = std::make_shared<std::string>();
  completion->add_option("SHELL", *shell, "bash or zsh")->type_name("{bash,zsh}")->required();
  completion->add_option("-o", *completion_out, "Write it here")->type_name("FILE");
  (*actions)[completion] = [completion, shell, completion_out, root_app] {
    if (int rc = leftover_error(*completion, "__completion takes one SHELL")) return rc;
    if (*shell != "bash" && *shell != "zsh") return usage_error(*completion, "SHELL is bash or zsh");
    return emit(*shell == "bash" ? bash_completion(*root_app) : zsh_completion(*root_app), *completion_out);
  };

  CLI::App* man = add_command(root, "__man", "Print the gc2cl.1 man page");
  man->group("");
  auto man_out = std::make_shared<std::string>();
  man->add_option("-o", *man_out, "Write it here")->type_name("FILE");
  (*actions)[man] = [man, man_out, root_app] {
    if (int rc = leftover_error(*man, "__man takes no arguments")) return rc;
    return emit(man_page(*root_app), *man_out);
  };
}

}  // namespace gc2cl::cli
