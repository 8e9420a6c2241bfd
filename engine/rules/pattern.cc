// Pattern compilation (holes -> RE2 segments + structural steps) and matching.
#include "rules/pattern.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "rules/lazy_regex.h"
#include "rules/regex_text.h"

namespace gc2cl {
namespace {

// memmem is much faster than std::string_view::find for literals whose first byte is common.
std::size_t find_literal(std::string_view haystack, const std::string& needle, std::size_t from) {
  if (from > haystack.size()) return std::string_view::npos;
  const void* hit = memmem(haystack.data() + from, haystack.size() - from, needle.data(), needle.size());
  return hit ? static_cast<std::size_t>(static_cast<const char*>(hit) - haystack.data())
             : std::string_view::npos;
}

bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_ident_char(char c) { return is_ident_start(c) || (c >= '0' && c <= '9'); }
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

const char* k_ident_re = "[A-Za-z_][A-Za-z0-9_]*";
const char* k_number_re =
    "(?:0[xX][0-9A-Fa-f]+|[0-9]+(?:\\.[0-9]*)?(?:[eE][+-]?[0-9]+)?|\\.[0-9]+(?:[eE][+-]?[0-9]+)?)"
    "(?:[uU](?:ll|LL|l|L)?|(?:ll|LL|l|L)[uU]?|[fF])?";
const char* k_type_re =
    "[A-Za-z_][A-Za-z0-9_]*(?:\\s+[A-Za-z_][A-Za-z0-9_]*)*(?:\\s*\\*(?:\\s*const\\b)?)*";

// Each any-of literal is one memmem over the text per find() that the gate answers.
constexpr std::size_t k_max_any_of = 16;

bool parse_kind(const std::string& name, HoleKind* kind) {
  static const struct { const char* name; HoleKind kind; } table[] = {
      {"ident", HoleKind::Ident},       {"number", HoleKind::Number},
      {"type", HoleKind::Type},         {"parens", HoleKind::Parens},
      {"brackets", HoleKind::Brackets}, {"braces", HoleKind::Braces},
      {"angles", HoleKind::Angles},     {"arg", HoleKind::Arg},
      {"args", HoleKind::Args}};
  for (const auto& entry : table) {
    if (name == entry.name) {
      *kind = entry.kind;
      return true;
    }
  }
  return false;
}

std::size_t skip_space(std::string_view view, std::size_t pos) {
  while (pos < view.size() && is_space(view[pos])) ++pos;
  return pos;
}

bool is_code_at(const MatchSubject& s, std::size_t i) {
  return s.mask == nullptr || s.mask[i] == ByteKind::Code;
}

char closer_for(char open) {
  switch (open) {
    case '(': return ')';
    case '[': return ']';
    case '{': return '}';
    case '<': return '>';
  }
  return '\0';
}

bool match_balanced(char open, const MatchSubject& s, std::size_t pos, Span* inner,
                    std::size_t* end) {
  const std::string_view v = s.view;
  if (pos >= v.size() || v[pos] != open || !is_code_at(s, pos)) return false;
  std::string stack(1, open);
  for (std::size_t i = pos + 1; i < v.size(); ++i) {
    if (!is_code_at(s, i)) continue;
    const char c = v[i];
    const bool angle_context = stack.back() == '<';
    if (c == '(' || c == '[' || c == '{') {
      stack.push_back(c);
    } else if (c == '<') {
      if (angle_context) stack.push_back(c);
    } else if (c == '>') {
      if (angle_context) stack.pop_back();
    } else if (c == ')' || c == ']' || c == '}') {
      if (closer_for(stack.back()) != c) return false;
      stack.pop_back();
    } else {
      continue;
    }
    if (stack.empty()) {
      *inner = Span{pos + 1, i};
      *end = i + 1;
      return true;
    }
  }
  return false;
}

// arg / args: up to a ',' (arg only) or an unbalanced closing bracket at depth 0.
bool match_argument(bool single, const MatchSubject& s, std::size_t pos, Span* inner,
                    std::size_t* end) {
  const std::string_view v = s.view;
  std::string stack;
  for (std::size_t i = pos; i < v.size(); ++i) {
    if (!is_code_at(s, i)) continue;
    const char c = v[i];
    if (c == '(' || c == '[' || c == '{') {
      stack.push_back(c);
      continue;
    }
    if (c == ')' || c == ']' || c == '}') {
      if (stack.empty()) {
        *end = i;
      } else {
        if (closer_for(stack.back()) != c) return false;
        stack.pop_back();
        continue;
      }
    } else if (stack.empty() && c == ';') {
      return false;
    } else if (stack.empty() && single && c == ',') {
      *end = i;
    } else {
      continue;
    }
    std::size_t last = i;
    while (last > pos && is_space(v[last - 1])) --last;
    *inner = Span{pos, last};
    return !(single && inner->empty());
  }
  return false;
}

}  // namespace

bool match_structural_hole(HoleKind kind, const MatchSubject& subject, std::size_t pos,
                           Span* inner, std::size_t* end) {
  pos = skip_space(subject.view, pos);
  switch (kind) {
    case HoleKind::Parens: return match_balanced('(', subject, pos, inner, end);
    case HoleKind::Brackets: return match_balanced('[', subject, pos, inner, end);
    case HoleKind::Braces: return match_balanced('{', subject, pos, inner, end);
    case HoleKind::Angles: return match_balanced('<', subject, pos, inner, end);
    case HoleKind::Arg: return match_argument(true, subject, pos, inner, end);
    case HoleKind::Args: return match_argument(false, subject, pos, inner, end);
    default: return false;
  }
}

const HoleValue* PatternMatch::hole(const std::string& name) const {
  for (const HoleValue& h : holes) {
    if (h.name == name) return &h;
  }
  return nullptr;
}

bool Pattern::has_hole(const std::string& name) const {
  for (const std::string& n : m_hole_names) {
    if (n == name) return true;
  }
  return false;
}

std::unique_ptr<Pattern> Pattern::read(const std::string& source, bool build, std::string* error) {
  std::unique_ptr<Pattern> p(new Pattern());
  p->m_source = source;
  std::string segment;
  // `build`: each segment's RE2 is built as the segment ends, so that errors come in the order
  // they always did (an RE2 error before a later hole's syntax error).
  auto flush = [&](bool force) -> bool {
    if (segment.empty() && !force) return true;
    Step step;
    step.is_regex = true;
    step.source = segment;
    if (build && !build_segment(&step, error)) return false;
    for (std::string& name : named_groups(segment)) p->m_hole_names.push_back(std::move(name));
    p->m_steps.push_back(std::move(step));
    segment.clear();
    return true;
  };
  for (std::size_t i = 0; i < source.size(); ++i) {
    const char c = source[i];
    if (c == '\\' && i + 1 < source.size()) {
      segment += c;
      segment += source[++i];
      continue;
    }
    if (c != '$' || i + 1 >= source.size() || source[i + 1] != '{') {
      segment += c;
      continue;
    }
    const std::size_t close = source.find('}', i + 2);
    if (close == std::string::npos) {
      *error = "unterminated hole '${' at offset " + std::to_string(i);
      return nullptr;
    }
    const std::string body = source.substr(i + 2, close - i - 2);
    const std::size_t colon = body.find(':');
    const std::string name = body.substr(0, colon);
    const std::string kind_name = colon == std::string::npos ? "ident" : body.substr(colon + 1);
    bool valid_name = !name.empty() && is_ident_start(name[0]);
    for (char n : name) valid_name = valid_name && is_ident_char(n);
    if (!valid_name) {
      *error = "invalid hole name '" + name + "' in '${" + body + "}'";
      return nullptr;
    }
    HoleKind kind;
    if (!parse_kind(kind_name, &kind)) {
      *error = "unknown hole kind '" + kind_name + "' in '${" + body +
               "}' (kinds: ident, number, type, parens, brackets, braces, angles, arg, args)";
      return nullptr;
    }
    i = close;
    if (kind == HoleKind::Ident) {
      segment += "\\b(?P<" + name + ">" + k_ident_re + ")\\b";
    } else if (kind == HoleKind::Number) {
      segment += "\\b(?P<" + name + ">" + k_number_re + ")";
    } else if (kind == HoleKind::Type) {
      segment += "\\b(?P<" + name + ">" + k_type_re + ")";
    } else {
      if (p->m_steps.empty() && segment.empty() &&
          (kind == HoleKind::Arg || kind == HoleKind::Args)) {
        *error = "a pattern cannot start with an '" + kind_name + "' hole";
        return nullptr;
      }
      if (!flush(false)) return nullptr;
      Step step;
      step.kind = kind;
      step.hole_name = name;
      p->m_steps.push_back(std::move(step));
      p->m_hole_names.push_back(name);
    }
  }
  if (!flush(p->m_steps.empty())) return nullptr;
  Step& first = p->m_steps.front();
  if (first.is_regex) {
    p->m_first_literal_prefix = literal_prefix(first.source);
    // A one- or two-byte prefix ("(") hits too often for memmem + anchored matching to pay off.
    if (p->m_first_literal_prefix.size() < 3) p->m_first_literal_prefix.clear();
  } else {
    p->m_first_is_bracket = true;
  }
  for (const Step& step : p->m_steps) {
    if (!step.is_regex) continue;
    std::string lit = longest_required_literal(step.source);
    if (lit.size() > p->m_required_literal.size()) p->m_required_literal = lit;
  }
  if (p->m_first_literal_prefix.size() > p->m_required_literal.size()) {
    p->m_required_literal = p->m_first_literal_prefix;
  }
  return p;
}

const std::vector<std::string>& Pattern::any_of_literals() const {
  // Worked out on the first find() that gets past the required literal (few patterns do), not
  // when the ruleset loads.
  m_any_of_once.run([this] {
    std::vector<std::string> best;
    for (const Step& step : m_steps) {
      if (!step.is_regex || folds_case(step.source)) continue;
      std::vector<std::string> set = literal_alternatives(step.source);
      // A literal holding another one adds nothing to "one of these is there" (__float2half_rn).
      std::vector<std::string> kept;
      for (const std::string& lit : set) {
        bool redundant = false;
        for (const std::string& other : set) {
          redundant = redundant || (&other != &lit && lit.find(other) != std::string::npos &&
                                    (other.size() < lit.size() || &other < &lit));
        }
        if (!redundant) kept.push_back(lit);
      }
      if (kept.size() > k_max_any_of) {
        // Too many to look for one by one: what they all start with is required too.
        std::string common = kept.front();
        for (const std::string& lit : kept) {
          std::size_t n = 0;
          while (n < common.size() && n < lit.size() && common[n] == lit[n]) ++n;
          common.resize(n);
        }
        kept = {common};
      }
      if (shortest(kept) > shortest(best)) best = std::move(kept);
    }
    // A gate only where it says more than the required literal.
    if (shortest(best) > m_required_literal.size()) m_any_of_literals = std::move(best);
  });
  return m_any_of_literals;
}

namespace {
// Duplicate names across segments (RE2 rejects duplicates within one segment itself).
bool duplicate_hole(const std::vector<std::string>& names, std::string* error) {
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = a + 1; b < names.size(); ++b) {
      if (names[a] == names[b]) {
        *error = "hole '" + names[a] + "' is defined twice";
        return true;
      }
    }
  }
  return false;
}

RE2::Options quiet_options() {
  RE2::Options options;
  options.set_log_errors(false);
  return options;
}
}  // namespace

bool Pattern::build_segment(Step* step, std::string* error) {
  // RE2 gets the segment with its group names made plain (strip_group_names); the source as
  // written where that rewrite does not apply, RE2 rejects it, or the group counts disagree, so
  // RE2's own words and reading hold there.
  std::string plain;
  std::vector<std::string> names;
  bool stripped = strip_group_names(step->source, &plain, &names);
  step->regex = std::make_unique<RE2>(stripped ? plain : step->source, quiet_options());
  if (stripped && (!step->regex->ok() ||
                   step->regex->NumberOfCapturingGroups() != static_cast<int>(names.size()))) {
    stripped = false;
    step->regex = std::make_unique<RE2>(step->source, quiet_options());
  }
  if (!step->regex->ok()) {
    *error = "invalid RE2 pattern: " + step->regex->error();
    return false;
  }
  step->group_count = step->regex->NumberOfCapturingGroups();
  if (stripped) {
    step->group_names = std::move(names);
    return true;
  }
  step->group_names.assign(static_cast<std::size_t>(step->group_count), "");
  for (const auto& entry : step->regex->CapturingGroupNames()) {
    step->group_names[static_cast<std::size_t>(entry.first - 1)] = entry.second;
  }
  return true;
}

bool Pattern::build_regexes(std::string* error) {
  for (Step& step : m_steps) {
    if (step.is_regex && !step.regex && !build_segment(&step, error)) return false;
  }
  // Only a first segment without a literal prefix is searched with it (find()); the others
  // jump from literal to literal, and compiling an unused RE2 was a tenth of a small run.
  Step& first = m_steps.front();
  if (first.is_regex && m_first_literal_prefix.empty() && m_steps.size() > 1 &&
      !m_steps[1].is_regex) {
    const HoleKind next = m_steps[1].kind;
    const char* opener = next == HoleKind::Parens     ? "\\("
                         : next == HoleKind::Brackets ? "\\["
                         : next == HoleKind::Braces   ? "\\{"
                         : next == HoleKind::Angles   ? "<"
                                                      : nullptr;
    if (opener != nullptr) {
      auto search = std::make_unique<RE2>("(?:" + first.regex->pattern() + ")\\s*" + opener, quiet_options());
      if (search->ok() && search->NumberOfCapturingGroups() == first.group_count) {
        first.search_regex = std::move(search);
      }
    }
  }
  return true;
}

std::unique_ptr<Pattern> Pattern::compile(const std::string& source, std::string* error) {
  std::unique_ptr<Pattern> p = read(source, /*build=*/true, error);
  if (!p) return nullptr;
  bool ok = false;
  p->m_built.run([&] { ok = p->build_regexes(error); });  // the search regex
  if (!ok) return nullptr;
  // The hole names as RE2 reads the segments (what the engine always used), in order.
  std::vector<std::string> names;
  for (const Step& step : p->m_steps) {
    if (!step.is_regex) {
      names.push_back(step.hole_name);
      continue;
    }
    for (const std::string& name : step.group_names) {
      if (!name.empty()) names.push_back(name);
    }
  }
  if (duplicate_hole(names, error)) return nullptr;
  p->m_parse_agrees = names == p->m_hole_names;
  p->m_hole_names = std::move(names);
  return p;
}

std::unique_ptr<Pattern> Pattern::parse(const std::string& source, std::string* error) {
  std::unique_ptr<Pattern> p = read(source, /*build=*/false, error);
  if (p && duplicate_hole(p->m_hole_names, error)) return nullptr;
  return p;
}

bool Pattern::regexes_built() const { return m_built.done(); }

void Pattern::ensure_regexes() const {
  // Once: the threads of `translate --jobs N` share one Ruleset; the first to need this
  // pattern builds it, the others wait, and all then read the RE2s it built.
  m_built.run([this] {
    std::string error;
    if (!const_cast<Pattern*>(this)->build_regexes(&error)) {
      stop_on_stale_validated_ruleset("pattern", m_source, error);
    }
  });
}

void Pattern::record_groups(const Step& step, const MatchSubject& subject,
                            const re2::StringPiece* groups, PatternMatch* out) const {
  for (int g = 0; g < step.group_count; ++g) {
    const std::string& name = step.group_names[static_cast<std::size_t>(g)];
    if (name.empty()) continue;
    const re2::StringPiece& piece = groups[g + 1];
    HoleValue value;
    value.name = name;
    if (piece.data() != nullptr) {
      const std::size_t b = static_cast<std::size_t>(piece.data() - subject.view.data());
      value.span = Span{b, b + piece.size()};
    } else {
      const std::size_t b = static_cast<std::size_t>(groups[0].data() - subject.view.data());
      value.span = Span{b, b};
    }
    out->holes.push_back(value);
  }
}

bool Pattern::match_steps(const MatchSubject& subject, std::size_t step_index, std::size_t pos,
                          PatternMatch* out) const {
  re2::StringPiece text(subject.view.data(), subject.view.size());
  std::vector<re2::StringPiece> groups;
  for (std::size_t s = step_index; s < m_steps.size(); ++s) {
    const Step& step = m_steps[s];
    if (step.is_regex) {
      groups.assign(static_cast<std::size_t>(step.group_count) + 1, re2::StringPiece());
      if (!step.regex->Match(text, pos, text.size(), RE2::ANCHOR_START, groups.data(),
                             step.group_count + 1)) {
        return false;
      }
      record_groups(step, subject, groups.data(), out);
      pos = static_cast<std::size_t>(groups[0].data() - text.data()) + groups[0].size();
    } else {
      Span inner;
      std::size_t end = 0;
      if (!match_structural_hole(step.kind, subject, pos, &inner, &end)) return false;
      if (s == 0) out->span.begin = skip_space(subject.view, pos);
      out->holes.push_back(HoleValue{step.hole_name, inner});
      pos = end;
    }
  }
  out->span.end = pos;
  return true;
}

bool Pattern::find(const MatchSubject& subject, std::size_t from, PatternMatch* out) const {
  const std::string_view v = subject.view;
  if (!m_required_literal.empty() &&
      find_literal(v, m_required_literal, from) == std::string_view::npos) {
    return false;
  }
  // Before this pattern's RE2s are built, a text holding none of its any-of literals is answered
  // without building them (an alternation's words: "(" alone says little); once built, RE2 is
  // quicker at saying no than several memmem.
  if (!m_built.done() && !any_of_literals().empty()) {
    bool any = false;
    for (const std::string& lit : m_any_of_literals) {
      if (find_literal(v, lit, from) != std::string_view::npos) {
        any = true;
        break;
      }
    }
    if (!any) return false;
  }
  ensure_regexes();
  re2::StringPiece text(v.data(), v.size());
  std::size_t pos = from;
  const Step& first = m_steps.front();
  std::vector<re2::StringPiece> groups(static_cast<std::size_t>(first.group_count) + 1);
  while (pos <= v.size()) {
    out->holes.clear();
    std::size_t start = 0;
    if (m_first_is_bracket) {
      const char open = first.kind == HoleKind::Parens     ? '('
                        : first.kind == HoleKind::Brackets ? '['
                        : first.kind == HoleKind::Braces   ? '{'
                                                           : '<';
      start = v.find(open, pos);
      if (start == std::string_view::npos) return false;
      out->span.begin = start;
      if (match_steps(subject, 0, start, out) && !out->span.empty()) return true;
      pos = start + 1;
      continue;
    }
    if (!m_first_literal_prefix.empty()) {
      start = find_literal(v, m_first_literal_prefix, pos);
      if (start == std::string_view::npos) return false;
      if (!first.regex->Match(text, start, text.size(), RE2::ANCHOR_START, groups.data(),
                              first.group_count + 1)) {
        pos = start + 1;
        continue;
      }
    } else {
      const RE2& search = first.search_regex ? *first.search_regex : *first.regex;
      if (!search.Match(text, pos, text.size(), RE2::UNANCHORED, groups.data(),
                        first.group_count + 1)) {
        return false;
      }
    }
    start = static_cast<std::size_t>(groups[0].data() - text.data());
    std::size_t first_end = start + groups[0].size();
    // The search regex ends on the structural hole's opening bracket: the hole starts there.
    if (first.search_regex && m_first_literal_prefix.empty()) --first_end;
    out->span.begin = start;
    record_groups(first, subject, groups.data(), out);
    if (match_steps(subject, 1, first_end, out) && !out->span.empty()) return true;
    pos = start + 1;
  }
  return false;
}

}  // namespace gc2cl
