// rules, cache and doctor: the commands about gc2cl's own rules, cache folder and machine.
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "doctor/doctor_command.h"
#include "pipeline/cache_command.h"
#include "pipeline/cache_limit.h"

namespace gc2cl::cli {
namespace {

struct RulesArgs {
  std::string action, id, report;
  RulesetChoice rules;
};

int run_rules_command(const CLI::App& cmd, const RulesArgs& a) {
  const std::string one_of = "rules takes one of list, test, lint, explain, new";
  if (int rc = leftover_error(cmd, one_of)) return rc;
  if (a.action.empty()) return usage_error(cmd, one_of);
  if (a.action == "explain" || a.action == "new") {
    if (a.id.empty()) {
      return usage_error(cmd, "rules " + a.action + " takes one " + (a.action == "new" ? "AREA/NAME" : "rule ID"));
    }
    if (a.action == "new" && !a.report.empty()) return usage_error(cmd, "unknown option '--report'");
    return finish(a.action == "explain" ? run_rules_explain(a.id, a.rules, a.report)
                                        : run_rules_new(a.id, a.rules));
  }
  if (!a.report.empty()) return usage_error(cmd, "unknown option '--report'");
  if (!a.id.empty()) return usage_error(cmd, one_of);
  if (a.action != "list" && a.action != "test" && a.action != "lint") {
    return usage_error(cmd, "unknown rules action '" + a.action + "' (list, test, lint, explain, new)");
  }
  return finish(run_rules(a.action, a.rules));
}

void add_rules(CLI::App& root, Actions* actions) {
  CLI::App* cmd = add_command(root, "rules", "List, test, lint, explain or scaffold rules");
  cmd->footer(
      "  rules list|test|lint          the ruleset's rules, their own examples run, the ruleset checked\n"
      "  rules explain ID [--report F] a rule's pattern, holes, scope, examples (and hits in report F)\n"
      "  rules new AREA/NAME           a new rule file in the last --extra-rules folder (or the ruleset)");
  auto a = std::make_shared<RulesArgs>();
  cmd->add_option("ACTION", a->action, "What to do")->type_name("{list,test,lint,explain,new}");
  cmd->add_option("ID", a->id, "The rule (explain) or AREA/NAME (new)")->type_name("ID");
  add_ruleset_options(cmd, &a->rules);
  cmd->add_option("--report", a->report, "explain: count the rule's hits in this gc2cl-report.json")
      ->type_name("FILE");
  (*actions)[cmd] = [cmd, a] { return run_rules_command(*cmd, *a); };
}

void add_cache(CLI::App& root, Actions* actions) {
  CLI::App* cmd = add_command(root, "cache", "Show, prune or empty gc2cl's cache folder");
  cmd->footer(
      "The cache folder is $GC2CL_CACHE_DIR (default ~/.cache/gc2cl); its verify/ area is kept under\n"
      "$GC2CL_CACHE_MAX (bytes or K/M/G, default 512M). info shows each area, prune removes what\n"
      "other gc2cl binaries left and trims verify/ to the cap, clear removes gc2cl's entries.");
  auto action = std::make_shared<std::string>();
  cmd->add_option("ACTION", *action, "What to do")->type_name("{info,prune,clear}");
  (*actions)[cmd] = [cmd, action] {
    if (int rc = leftover_error(*cmd, "cache takes one of info, prune, clear")) return rc;
    if (action->empty()) return usage_error(*cmd, "cache takes one of info, prune, clear");
    if (*action != "info" && *action != "prune" && *action != "clear") {
      return usage_error(*cmd, "unknown cache action '" + *action + "' (info, prune, clear)");
    }
    const CacheMax max = cache_max_from_env();
    if (!max.error.empty()) return usage_error(*cmd, max.error);
    return finish(run_cache(*action, max.bytes));
  };
}

void add_doctor(CLI::App& root, Actions* actions) {
  CLI::App* cmd = add_command(root, "doctor",
                              "Show the OpenCL devices (and the target profiles each satisfies), the host "
                              "compiler, the optional libraries and the cache");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print it as JSON");
  (*actions)[cmd] = [cmd, json] {
    if (int rc = leftover_error(*cmd, "doctor takes no arguments")) return rc;
    const CacheMax max = cache_max_from_env();  // a bad GC2CL_CACHE_MAX: the default, reported
    CommandResult result = run_doctor(*json, max.bytes);
    if (!max.error.empty()) std::cerr << "gc2cl: doctor: " << max.error << " (the default cap is shown)\n";
    return finish(result);
  };
}

}  // namespace

void add_tool_commands(CLI::App& root, Actions* actions) {
  add_rules(root, actions);
  add_cache(root, actions);
  add_doctor(root, actions);
}

}  // namespace gc2cl::cli
