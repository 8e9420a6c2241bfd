// gc2cl.1 from the command definitions (generated_docs.h).
#include <sstream>

#include "cli/generated_docs.h"
#include "pipeline/translate.h"

namespace gc2cl::cli {
namespace {

// Text safe in troff: backslashes and dashes escaped, no line starting with a control character.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
    line_start = c == '\n';
  }
  return out;
}

std::string option_label(const CLI::Option& o) {
  std::string names;
  for (const std::string& s : o.get_snames()) names += (names.empty() ? "" : ", ") + std::string("-") + s;
  for (const std::string& l : o.get_lnames()) names += (names.empty() ? "" : ", ") + std::string("--") + l;
  std::string label = "\\fB" + roff(names) + "\\fR";
  if (o.get_type_size() != 0) label += " \\fI" + roff(o.get_type_name()) + "\\fR";
  return label;
}

}  // namespace

std::string man_page(const CLI::App& root) {
  std::ostringstream o;
  o << ".\\\" Generated from the gc2cl command definitions at build time; do not edit.\n"
    << ".TH GC2CL 1 \"\" \"gc2cl " << gc2cl_version() << "\" \"User Commands\"\n"
    << ".SH NAME\ngc2cl \\- " << roff(root.get_description()) << "\n"
    << ".SH SYNOPSIS\n.B gc2cl\n.I COMMAND\n.RI [ OPTIONS ]\n.br\n.B gc2cl help\n.I COMMAND\n"
    << ".SH COMMANDS\n";
  for (const CLI::App* c : visible_commands(root)) {
    std::string synopsis = "gc2cl " + c->get_name();
    for (const CLI::Option* opt : c->get_options())
      if (opt->get_positional() && !opt->nonpositional()) synopsis += " " + opt->get_name(true);
    o << ".SS \"" << roff(synopsis) << "\"\n" << roff(c->get_description()) << ".\n";
    const std::string footer = c->get_footer();
    if (!footer.empty() && footer != "\n") o << ".PP\n.nf\n" << roff(footer) << "\n.fi\n";
    for (const CLI::Option* opt : c->get_options()) {
      if (opt->get_positional() && !opt->nonpositional()) continue;
      o << ".TP\n" << option_label(*opt) << "\n" << roff(opt->get_description()) << "\n";
    }
  }
  o << ".SH EXIT STATUS\n"
       ".TP\n0\nsuccess\n.TP\n1\nusage error (unknown option, bad value)\n"
       ".TP\n2\ninvalid ruleset, target profile, input or \\-\\-device; refused out\\-dir\n"
       ".TP\n3\n\\-\\-strict and unsupported constructs remain; \\-\\-check found build errors or no OpenCL "
       "platform; verify found a mismatch\n"
       ".TP\n4\nwrite failure\n"
       ".SH ENVIRONMENT\n"
       ".TP\n.B CXX\nthe host C++ compiler (default c++)\n"
       ".TP\n.B GC2CL_CACHE_DIR\nthe cache folder (default ~/.cache/gc2cl)\n"
       ".TP\n.B GC2CL_CACHE_MAX\nthe cap of the cache's verify/ area (bytes or K/M/G, default 512M)\n"
       ".TP\n.B CI\nset: no progress line unless \\-\\-progress\n"
       ".SH SEE ALSO\nrulesets/README.md (the rule language and report format), docs/verify.md\n";
  return o.str();
}

std::vector<const CLI::App*> visible_commands(const CLI::App& root) {
  return root.get_subcommands([](const CLI::App* c) { return !c->get_group().empty(); });
}

std::vector<std::string> choices_of(const CLI::Option& option) {
  const std::string t = option.get_type_name();
  if (t.size() < 2 || t.front() != '{' || t.back() != '}') return {};
  std::vector<std::string> out;
  std::string word;
  for (char c : t.substr(1, t.size() - 2) + ",") {
    if (c == ',') {
      if (!word.empty()) out.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return out;
}

bool takes_dir(const CLI::Option& option) {
  const std::string t = option.get_type_name();
  return t == "DIR" || t == "WORKDIR";
}

bool takes_path(const CLI::Option& option) {
  const std::string t = option.get_type_name();
  return takes_dir(option) || t.find("FILE") != std::string::npos || t == "OUT" || t == "REVIEW.html";
}

}  // namespace gc2cl::cli
