// Options several commands share, and validators whose messages name the allowed values.
#include <cstdlib>

#include "cli/command.h"

namespace gc2cl::cli {

void add_ruleset_options(CLI::App* app, RulesetChoice* rules) {
  app->add_option("--ruleset", rules->ruleset_dir, "Ruleset folder (default: the built-in GPU Coder ruleset)")
      ->type_name("DIR");
  app->add_option("--extra-rules", rules->extra_rules, "Another folder of rules (repeatable)")
      ->type_name("DIR")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void add_target_option(CLI::App* app, std::string* target) {
  // Checked when loaded (GC2CL-E024, exit 2, naming the folder it looked in), as before.
  app->add_option("--target", *target,
                  "Target profile: a NAME from rulesets/targets (pocl-cpu, kalray-mppa-coolidge2, "
                  "opencl-1.2-embedded) or a profile FILE")
      ->type_name("NAME|FILE");
}

CLI::Option* add_device_option(CLI::App* app, std::string* device) {
  return app
      ->add_option("--device", *device,
                   "OpenCL device: the first whose platform or device name holds SELECTOR "
                   "(case-insensitive; see gc2cl doctor); default the first device")
      ->type_name("SELECTOR");
}

CLI::Validator integer_in(unsigned long long min, unsigned long long max, const std::string& note) {
  const std::string allowed = "takes an integer from " + std::to_string(min) + " to " + std::to_string(max) +
                              (note.empty() ? "" : " (" + note + ")");
  return CLI::Validator(
      [min, max, allowed](std::string& v) -> std::string {
        if (v.empty() || v.size() > 19 || v.find_first_not_of("0123456789") != std::string::npos)
          return allowed + ", not '" + v + "'";
        const unsigned long long n = std::strtoull(v.c_str(), nullptr, 10);
        return n < min || n > max ? allowed + ", not " + v : std::string();
      },
      "");
}

CLI::Validator real_in(double min, double max, bool open, const std::string& what) {
  return CLI::Validator(
      [min, max, open, what](std::string& v) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        const bool number = end != v.c_str() && *end == '\0';
        const bool inside = open ? (x > min && x < max) : (x >= min && x <= max);
        return number && inside ? std::string() : "takes " + what + ", not '" + v + "'";
      },
      "");
}

}  // namespace gc2cl::cli
