// Pattern: a rule's RE2 pattern with engine-provided holes (`${name:kind}`), compiled into RE2
// segments and structural holes (balanced groups, arguments) that the engine matches itself,
// because RE2 cannot balance brackets. See rulesets/README.md, "Patterns and holes".
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <re2/re2.h>

#include "rules/build_once.h"
#include "source_text.h"
#include "span.h"

namespace gc2cl {

enum class HoleKind { Ident, Number, Type, Parens, Brackets, Braces, Angles, Arg, Args, Group };

struct HoleValue {
  std::string name;
  Span span;  // in the matched text; for bracket holes the inside, without the brackets
};

struct PatternMatch {
  Span span;
  std::vector<HoleValue> holes;
  const HoleValue* hole(const std::string& name) const;
};

// What a pattern is matched against: a view of the text (code bytes, or more when a rule opts in)
// and the mask of the real text, which bracket balancing consults so that brackets in comments and
// strings never count, whatever the view shows.
struct MatchSubject {
  std::string_view view;
  const ByteKind* mask = nullptr;  // same length as view; nullptr = every byte is code
};

class Pattern {
 public:
  // Compiles `source`; on failure returns nullptr and sets `*error` (RE2's message for bad RE2).
  static std::unique_ptr<Pattern> compile(const std::string& source, std::string* error);
  // Reads the holes and literals of `source` now (every error but RE2's is reported the same) and
  // leaves its RE2 segments to the first find() that gets past the required literal: for a pattern
  // already known to compile (a validated ruleset, pipeline/ruleset_validated.h). Should RE2 reject
  // it after all, that first find() stops the process with exit code 2.
  static std::unique_ptr<Pattern> parse(const std::string& source, std::string* error);

  // The first match whose start is >= `from`, or false. Safe to call from several threads at once.
  bool find(const MatchSubject& subject, std::size_t from, PatternMatch* out) const;

  // Whether the RE2 segments are built (compile(), or a parse() that find() needed).
  bool regexes_built() const;
  // Whether parse() of this source gives the same hole names, in order, as RE2 did here; only a
  // compile()d pattern knows (a parse()d one answers true).
  bool parse_agrees() const { return m_parse_agrees; }

  const std::vector<std::string>& hole_names() const { return m_hole_names; }
  bool has_hole(const std::string& name) const;
  // A literal every match contains (for a quick "cannot match this text" test); may be empty.
  const std::string& required_literal() const { return m_required_literal; }
  // Literals one of which every match contains (an alternation's words), when they say more than
  // required_literal(); may be empty. Worked out on the first call, thread-safe.
  const std::vector<std::string>& any_of_literals() const;

 private:
  struct Step {
    bool is_regex = false;
    std::string source;                     // is_regex: the segment's RE2 text
    // The RE2 parts below are built by build_regexes(), once, before any match reads them.
    std::unique_ptr<RE2> regex;             // is_regex
    // The regex followed by `\s*` and the opening bracket of the structural hole after it, used to
    // search for the first step: far fewer candidates than the regex alone (same capture groups).
    std::unique_ptr<RE2> search_regex;
    std::vector<std::string> group_names;   // index i = capture group i+1 ("" = unnamed)
    int group_count = 0;
    HoleKind kind = HoleKind::Parens;       // !is_regex
    std::string hole_name;                  // !is_regex
  };
  static std::unique_ptr<Pattern> read(const std::string& source, bool build, std::string* error);
  static bool build_segment(Step* step, std::string* error);  // false: RE2 rejected it
  bool build_regexes(std::string* error);  // the segments not built yet, and the search regex
  void ensure_regexes() const;
  bool match_steps(const MatchSubject& subject, std::size_t step_index, std::size_t pos,
                   PatternMatch* out) const;
  void record_groups(const Step& step, const MatchSubject& subject,
                     const re2::StringPiece* groups, PatternMatch* out) const;

  std::string m_source;
  std::vector<Step> m_steps;
  std::vector<std::string> m_hole_names;  // from RE2 once compile()d; from the text when parse()d
  bool m_parse_agrees = true;
  BuildOnce m_built;
  std::string m_required_literal;
  BuildOnce m_any_of_once;
  mutable std::vector<std::string> m_any_of_literals;  // written inside m_any_of_once only
  std::string m_first_literal_prefix;  // literal the first segment's matches start with
  bool m_first_is_bracket = false;
};

// Structural matching primitives, exposed for tests. `pos` is where the hole starts (whitespace is
// skipped first). On success returns true, `inner` is the hole's value span and `*end` the position
// matching continues from.
bool match_structural_hole(HoleKind kind, const MatchSubject& subject, std::size_t pos,
                           Span* inner, std::size_t* end);

}  // namespace gc2cl
