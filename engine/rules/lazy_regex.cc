#include "rules/lazy_regex.h"

#include <cstdio>
#include <cstdlib>

namespace gc2cl {

void stop_on_stale_validated_ruleset(const char* what, const std::string& source, const std::string& error) {
  std::fprintf(stderr,
               "gc2cl: error: a %s of a validated ruleset does not compile: %s\n"
               "  regex: %s\n  (delete the gc2cl cache folder to validate the ruleset again)\n",
               what, error.c_str(), source.c_str());
  std::fflush(stderr);
  std::_Exit(2);
}

bool LazyRegex::build(std::string* error) const {
  RE2::Options options;
  options.set_log_errors(false);
  m_re = std::make_unique<RE2>(m_source, options);
  if (!m_re->ok()) {
    *error = m_re->error();
    return false;
  }
  return true;
}

std::unique_ptr<LazyRegex> LazyRegex::compile(const std::string& source, std::string* error) {
  std::unique_ptr<LazyRegex> re(new LazyRegex(source));
  bool ok = false;
  re->m_once.run([&] { ok = re->build(error); });
  return ok ? std::move(re) : nullptr;
}

std::unique_ptr<LazyRegex> LazyRegex::later(const std::string& source) {
  return std::unique_ptr<LazyRegex>(new LazyRegex(source));
}

const RE2& LazyRegex::get() const {
  m_once.run([this] {
    std::string error;
    if (!build(&error)) stop_on_stale_validated_ruleset("condition", m_source, error);
  });
  return *m_re;
}

}  // namespace gc2cl
