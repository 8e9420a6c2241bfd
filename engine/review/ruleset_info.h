// The rule descriptions a review shows, taken from the loaded ruleset: each rule's description,
// status and message, and the leftover checks' messages (the report carries only hit counts).
#pragma once
#include <vector>

#include "review/review_input.h"
#include "rules/ruleset.h"

namespace gc2cl {

std::vector<RuleInfo> describe_ruleset(const Ruleset& ruleset);

}  // namespace gc2cl
