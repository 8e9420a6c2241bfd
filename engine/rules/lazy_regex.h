// LazyRegex: an RE2 for a rule's `where:` condition, built when the ruleset loads (compile()) or,
// for a ruleset already validated (pipeline/ruleset_validated.h), the first time a match needs it.
// Building is thread-safe (BuildOnce): `translate --jobs N` shares one Ruleset.
#pragma once
#include <memory>
#include <string>

#include <re2/re2.h>

#include "rules/build_once.h"

namespace gc2cl {

// A regex of a validated ruleset that RE2 rejects when first built (the marker was stale): says so
// and stops the process with exit code 2. `what` is "pattern" or "condition".
[[noreturn]] void stop_on_stale_validated_ruleset(const char* what, const std::string& source,
                                                  const std::string& error);

class LazyRegex {
 public:
  // Builds now; nullptr and `*error` (RE2's message) when RE2 rejects `source`.
  static std::unique_ptr<LazyRegex> compile(const std::string& source, std::string* error);
  // Builds on the first get(); should RE2 reject it then, the process stops with exit code 2.
  static std::unique_ptr<LazyRegex> later(const std::string& source);

  const RE2& get() const;
  bool built() const { return m_once.done(); }

 private:
  explicit LazyRegex(std::string source) : m_source(std::move(source)) {}
  bool build(std::string* error) const;

  std::string m_source;
  BuildOnce m_once;
  mutable std::unique_ptr<RE2> m_re;  // written inside m_once only
};

}  // namespace gc2cl
