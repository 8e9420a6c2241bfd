// Bash and zsh completion scripts from the command definitions (generated_docs.h).
#include <sstream>

#include "cli/generated_docs.h"
#include "doctor/profile_fit.h"

namespace gc2cl::cli {
namespace {

std::vector<std::string> names_of(const CLI::Option& o) {
  std::vector<std::string> out;
  for (const std::string& s : o.get_snames()) out.push_back("-" + s);
  for (const std::string& l : o.get_lnames()) out.push_back("--" + l);
  return out;
}

bool takes_value(const CLI::Option& o) { return o.get_type_size() != 0; }

// The words an option's value may be: its choices, or the built-in target profiles for --target.
std::vector<std::string> value_words(const CLI::Option& o) {
  std::vector<std::string> words = choices_of(o);
  if (o.check_lname("target")) {
    for (const TargetProfile& p : builtin_target_profiles()) words.push_back(p.name);
  }
  return words;
}

std::string joined(const std::vector<std::string>& words, const char* sep = " ") {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
  return out;
}

// A description safe inside zsh's '...[DESCRIPTION]...' specs.
std::string zsh_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '[' || c == ']' || c == ':' || c == '\'' || c == '\\' || c == '`' || c == '$') continue;
    out += c;
  }
  return out;
}

std::string zsh_action(const CLI::Option& o) {
  const std::vector<std::string> words = value_words(o);
  if (!words.empty()) return takes_path(o) ? "_alternative 'w:word:(" + joined(words) + ")' 'f:file:_files'"
                                          : "(" + joined(words) + ")";
  if (takes_dir(o)) return "_files -/";
  if (takes_path(o)) return "_files";
  return " ";
}

}  // namespace

std::string bash_completion(const CLI::App& root) {
  const std::vector<const CLI::App*> commands = visible_commands(root);
  std::vector<std::string> names;
  for (const CLI::App* c : commands) names.push_back(c->get_name());
  std::ostringstream o;
  o << "# bash completion for gc2cl, generated from its command definitions at build time; do not edit\n"
       "_gc2cl() {\n"
       "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} cmd='' i\n"
       "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
       "    case ${COMP_WORDS[i]} in\n"
       "      " << joined(names, "|") << ") cmd=${COMP_WORDS[i]}; break ;;\n"
       "    esac\n"
       "  done\n"
       "  if [ -z \"$cmd\" ]; then\n"
       "    COMPREPLY=($(compgen -W \"" << joined(names) << " --help --version\" -- \"$cur\"))\n"
       "    return\n"
       "  fi\n"
       "  case $cmd in\n";
  for (const CLI::App* c : commands) {
    std::vector<std::string> flags, positional_words;
    bool positional_dir = false;
    o << "    " << c->get_name() << ")\n      case $prev in\n";
    for (const CLI::Option* opt : c->get_options()) {
      if (opt->get_positional() && !opt->nonpositional()) {
        for (const std::string& w : value_words(*opt)) positional_words.push_back(w);
        positional_dir = positional_dir || takes_dir(*opt);
        continue;
      }
      const std::vector<std::string> n = names_of(*opt);
      flags.insert(flags.end(), n.begin(), n.end());
      if (!takes_value(*opt)) continue;
      const std::vector<std::string> words = value_words(*opt);
      o << "        " << joined(n, "|") << ") COMPREPLY=(";
      if (!words.empty()) o << "$(compgen -W \"" << joined(words) << "\" -- \"$cur\")";
      if (takes_dir(*opt)) o << " $(compgen -d -- \"$cur\")";
      else if (takes_path(*opt)) o << " $(compgen -f -- \"$cur\")";
      o << "); return ;;\n";
    }
    o << "      esac\n"
         "      if [[ $cur == -* ]]; then COMPREPLY=($(compgen -W \"" << joined(flags) << "\" -- \"$cur\")); return; fi\n"
         "      COMPREPLY=(";
    if (!positional_words.empty()) o << "$(compgen -W \"" << joined(positional_words) << "\" -- \"$cur\")";
    if (positional_dir) o << " $(compgen -d -- \"$cur\")";
    o << ") ;;\n";
  }
  o << "  esac\n"
       "}\n"
       "complete -o filenames -F _gc2cl gc2cl\n";
  return o.str();
}

std::string zsh_completion(const CLI::App& root) {
  const std::vector<const CLI::App*> commands = visible_commands(root);
  std::ostringstream o;
  o << "#compdef gc2cl\n"
       "# zsh completion for gc2cl, generated from its command definitions at build time; do not edit\n"
       "_gc2cl() {\n"
       "  local state line\n"
       "  _arguments -C '--version[Print the version]' '(-h --help)'{-h,--help}'[Print help]' \\\n"
       "    '1: :->command' '*:: :->arguments'\n"
       "  case $state in\n"
       "    command)\n"
       "      _values 'gc2cl command'";
  for (const CLI::App* c : commands)
    o << " \\\n        '" << c->get_name() << "[" << zsh_text(c->get_description()) << "]'";
  o << " ;;\n"
       "    arguments)\n"
       "      case $line[1] in\n";
  for (const CLI::App* c : commands) {
    o << "        " << c->get_name() << ")\n          _arguments";
    int position = 0;
    for (const CLI::Option* opt : c->get_options()) {
      const std::string text = zsh_text(opt->get_description());
      if (opt->get_positional() && !opt->nonpositional()) {
        o << " \\\n            '" << ++position << ":" << zsh_text(opt->get_name(true)) << ":" << zsh_action(*opt) << "'";
        continue;
      }
      const bool repeat = opt->get_expected_max() > 1;
      for (const std::string& n : names_of(*opt)) {
        o << " \\\n            '" << (repeat ? "*" : "") << n << "[" << text << "]";
        if (takes_value(*opt)) o << ":" << zsh_text(opt->get_type_name()) << ":" << zsh_action(*opt);
        o << "'";
      }
    }
    o << " ;;\n";
  }
  o << "      esac ;;\n"
       "  esac\n"
       "}\n"
       "_gc2cl \"$@\"\n";
  return o.str();
}

}  // namespace gc2cl::cli
