#include "review/ruleset_info.h"

namespace gc2cl {

std::vector<RuleInfo> describe_ruleset(const Ruleset& ruleset) {
  std::vector<RuleInfo> infos;
  for (const CompiledRule& rule : ruleset.rules) {
    RuleInfo info;
    info.id = rule.spec.id;
    info.description = rule.spec.description;
    info.status = rule.spec.status;
    info.message = rule.spec.message;
    infos.push_back(std::move(info));
  }
  for (const Leftover& leftover : ruleset.leftovers) {
    RuleInfo info;
    info.id = leftover.id;
    info.description = leftover.message;
    info.status = "leftover check";
    info.message = leftover.hint;
    infos.push_back(std::move(info));
  }
  return infos;
}

}  // namespace gc2cl
