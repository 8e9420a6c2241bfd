// Phase-by-phase rule application and the leftover scan.
#include "rules/apply.h"

#include <string.h>

#include <algorithm>
#include <map>
#include <memory>

#include <re2/re2.h>
#include <re2/set.h>

#include "rules/error_codes.h"
#include "structure.h"

namespace gc2cl {
namespace {

constexpr int k_max_passes = 32;

// A document may grow to this many times its input (plus a floor for tiny inputs): a rule whose
// replacement keeps matching, or that turns every byte into many, is stopped before it exhausts
// memory. Real rulesets stay well under 2x.
constexpr std::size_t k_max_growth = 32;
constexpr std::size_t k_growth_floor = std::size_t{1} << 20;

// The rule whose edits add the most bytes.
std::string largest_grower(const std::vector<Edit>& edits) {
  std::map<std::string, long long> growth;
  for (const Edit& e : edits)
    growth[e.rule] += static_cast<long long>(e.text.size()) - static_cast<long long>(e.span.size());
  return std::max_element(growth.begin(), growth.end(),
                          [](const auto& a, const auto& b) { return a.second < b.second; })
      ->first;
}

// A view keeping the byte kinds a rule sees; everything else becomes a space (newlines kept).
std::string build_view(const SourceText& text, unsigned sees) {
  const std::string& bytes = text.bytes();
  std::string view(bytes.size(), ' ');
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const char c = bytes[i];
    bool keep = false;
    switch (text.kind(i)) {
      case ByteKind::Code: keep = (sees & k_sees_code) != 0; break;
      case ByteKind::LineComment:
      case ByteKind::BlockComment: keep = (sees & k_sees_comments) != 0; break;
      case ByteKind::String:
      case ByteKind::Char: keep = (sees & k_sees_strings) != 0 || c == '"' || c == '\''; break;
      case ByteKind::Preprocessor: keep = (sees & k_sees_preprocessor) != 0; break;
    }
    view[i] = (keep || c == '\n') ? c : ' ';
  }
  return view;
}

// The current text, masked, with views built on demand.
class Subject {
 public:
  explicit Subject(const SourceText& text) : m_text(text) {}
  const SourceText& text() const { return m_text; }
  MatchSubject for_rule(unsigned sees) {
    if (sees == k_sees_code) return MatchSubject{m_text.code_view(), m_text.mask().data()};
    if (sees == (k_sees_code | k_sees_preprocessor)) {
      return MatchSubject{m_text.code_and_preprocessor_view(), m_text.mask().data()};
    }
    auto it = m_views.find(sees);
    if (it == m_views.end()) it = m_views.emplace(sees, build_view(m_text, sees)).first;
    return MatchSubject{it->second, m_text.mask().data()};
  }
  const Structure& structure() {
    if (!m_structure) m_structure = std::make_unique<Structure>(scan_structure(m_text));
    return *m_structure;
  }

 private:
  const SourceText& m_text;
  std::map<unsigned, std::string> m_views;
  std::unique_ptr<Structure> m_structure;
};

bool inside_ok(Inside inside, const Structure& structure, std::size_t pos) {
  if (inside == Inside::Any) return true;
  // Top-level functions come in source order and do not nest: binary search on the body start.
  const auto& fns = structure.functions;
  auto it = std::upper_bound(fns.begin(), fns.end(), pos, [](std::size_t p, const Function& f) {
    return p < (f.is_definition ? f.body.begin : f.decl.begin);
  });
  while (it != fns.begin()) {
    --it;
    if (!it->is_definition || it->body.empty()) continue;
    if (pos >= it->body.end) return false;
    switch (inside) {
      case Inside::Kernel: return it->kind == FunctionKind::Global;
      case Inside::DeviceFunction:
        return it->kind == FunctionKind::Device || it->kind == FunctionKind::HostDevice;
      case Inside::HostFunction: return it->kind == FunctionKind::Host;
      case Inside::Any: return true;
    }
  }
  return false;
}

bool conditions_ok(const CompiledRule& rule, const PatternMatch& m, const std::string& bytes) {
  for (const Condition& c : rule.conditions) {
    const HoleValue* h = m.hole(c.hole);
    const std::string value = h ? bytes.substr(h->span.begin, h->span.size()) : std::string();
    if (c.matches && !RE2::FullMatch(value, c.matches->get())) return false;
    if (c.not_matches && RE2::FullMatch(value, c.not_matches->get())) return false;
  }
  return true;
}

struct Candidate {
  Span span;
  std::string text;
  const CompiledRule* rule = nullptr;
  std::size_t order = 0;  // rule order, to keep sorting stable across rules
};

}  // namespace

void locate(const Document& document, const SourceText& current, std::size_t offset,
            Diagnostic* d) {
  std::size_t source = 0;
  if (document.source_offset(offset, &source)) {
    const LineCol lc = document.original().line_col(source);
    d->file = document.original().path();
    d->line = lc.line;
    d->col = lc.col;
  } else {
    const LineCol lc = current.line_col(offset);
    d->file = document.name();
    d->line = lc.line;
    d->col = lc.col;
  }
}

struct RuleEngine::LeftoverPrefilter {
  re2::RE2::Set set{latin1(), re2::RE2::UNANCHORED};
  std::vector<int> index;  // per leftover: its literal's index in `set`, -1 = no literal
  static re2::RE2::Options latin1() {
    re2::RE2::Options o;
    o.set_encoding(re2::RE2::Options::EncodingLatin1);
    o.set_log_errors(false);
    return o;
  }
};

RuleEngine::RuleEngine(const Ruleset& ruleset, std::vector<const CompiledRule*> only)
    : m_ruleset(ruleset), m_phases(ruleset.phases.size()) {
  auto prefilter = std::make_shared<LeftoverPrefilter>();
  bool ok = true;
  for (const Leftover& lo : ruleset.leftovers) {
    const std::string& lit = lo.pattern->required_literal();
    int index = -1;
    if (!lit.empty()) {
      index = prefilter->set.Add(re2::RE2::QuoteMeta(lit), nullptr);
      ok = ok && index >= 0;
    }
    prefilter->index.push_back(index);
  }
  if (ok && prefilter->set.Compile()) m_leftover_prefilter = std::move(prefilter);
  if (only.empty()) {
    for (const CompiledRule& rule : ruleset.rules) only.push_back(&rule);
  }
  for (const CompiledRule* rule : only) {
    PhaseRules& phase = m_phases[static_cast<std::size_t>(rule->phase_index)];
    phase.rules.push_back(rule);
    phase.any_inside = phase.any_inside || rule->inside != Inside::Any;
    phase.any_repeat = phase.any_repeat || rule->spec.repeat;
  }
}

void RuleEngine::register_rules(RuleHits* hits) const {
  for (const PhaseRules& phase : m_phases) {
    for (const CompiledRule* rule : phase.rules) hits->emplace(rule->id(), 0);
  }
}

ApplyOutcome RuleEngine::apply(Document document, Scope scope, RuleHits* hits) const {
  ApplyOutcome outcome;
  register_rules(hits);
  std::unique_ptr<Subject> subject;
  const std::size_t max_size = k_max_growth * document.text().size() + k_growth_floor;
  bool too_big = false;
  for (std::size_t p = 0; p < m_phases.size() && !too_big; ++p) {
    const PhaseRules& phase = m_phases[p];
    std::vector<const CompiledRule*> active;
    for (const CompiledRule* rule : phase.rules) {
      if (rule->applies_to(scope)) active.push_back(rule);
    }
    if (active.empty()) continue;
    // A rule whose required literal is absent from the raw text cannot match its (narrower)
    // view either: skip such rules, and the phase, before paying for a re-mask.
    {
      std::vector<const CompiledRule*> possible;
      for (const CompiledRule* rule : active) {
        const std::string& lit = rule->pattern->required_literal();
        if (lit.empty() || memmem(document.text().data(), document.text().size(), lit.data(),
                                  lit.size()) != nullptr) {
          possible.push_back(rule);
        }
      }
      active.swap(possible);
    }
    if (active.empty()) continue;
    // Outer edits deferred around an inner one: the rule and the span (in the current text) it
    // must cover again. Only those rules, and only around those spans, re-run for them, so a rule
    // that is not `repeat` never applies twice anywhere else.
    std::vector<std::pair<const CompiledRule*, Span>> deferred;
    for (int pass = 1;; ++pass) {
      if (!subject) subject = std::make_unique<Subject>(document.current());
      const std::string& bytes = subject->text().bytes();
      std::vector<Candidate> candidates;
      bool unmapped = false;
      auto deferred_at = [&](const CompiledRule* rule, Span span) {
        for (const auto& [r, inner] : deferred)
          if (r == rule && span.begin <= inner.begin && inner.end <= span.end) return true;
        return false;
      };
      for (std::size_t r = 0; r < active.size(); ++r) {
        const CompiledRule& rule = *active[r];
        const bool rerun = std::any_of(deferred.begin(), deferred.end(),
                                       [&](const auto& d) { return d.first == &rule; });
        if (pass > 1 && !rule.spec.repeat && !rerun) continue;
        if (pass > 1 && rule.report_only) continue;
        const MatchSubject view = subject->for_rule(rule.sees);
        std::size_t from = 0;
        PatternMatch m;
        while (from <= view.view.size() && rule.pattern->find(view, from, &m)) {
          if (!conditions_ok(rule, m, bytes) ||
              (rule.inside != Inside::Any &&
               !inside_ok(rule.inside, subject->structure(), m.span.begin))) {
            from = m.span.begin + 1;
            continue;
          }
          from = m.span.end;
          if (rule.report_only) {
            ++(*hits)[rule.id()];
            Diagnostic d;
            d.code = rule.code;
            d.severity = rule.severity;
            d.rule = rule.id();
            d.message = rule.spec.message;
            d.hint = rule.spec.hint;
            locate(document, subject->text(), m.span.begin, &d);
            outcome.diagnostics.push_back(std::move(d));
            continue;
          }
          std::string text;
          bool ok = true;
          for (const Template::Part& part : rule.replacement.parts()) {
            if (!part.is_hole) {
              text += part.text;
              continue;
            }
            const HoleValue* h = m.hole(part.text);
            std::string value = h ? bytes.substr(h->span.begin, h->span.size()) : std::string();
            if (!part.map.empty()) {
              const auto& table = rule.spec.maps.at(part.map);
              auto it = table.find(value);
              if (it == table.end()) {
                Diagnostic d;
                d.code = codes::k_unmapped;
                d.severity = Severity::Error;
                d.rule = rule.id();
                d.message = "'" + value + "' is not in map '" + part.map + "'";
                d.hint = "add it under maps: " + part.map + ", or narrow the pattern";
                locate(document, subject->text(), h ? h->span.begin : m.span.begin, &d);
                outcome.diagnostics.push_back(std::move(d));
                ok = false;
                break;
              }
              value = it->second;
            }
            text += value;
          }
          if (!ok) {
            unmapped = true;
            continue;
          }
          if (pass > 1 && !rule.spec.repeat && !deferred_at(&rule, m.span)) continue;
          candidates.push_back(Candidate{m.span, std::move(text), &rule, r});
        }
      }
      if (unmapped) outcome.failed = true;
      if (candidates.empty()) break;
      if (pass > k_max_passes) {
        Diagnostic d;
        d.code = codes::k_repeat_limit;
        d.severity = Severity::Error;
        d.rule = candidates.front().rule->id();
        d.message = "rule still matches after " + std::to_string(k_max_passes) + " passes";
        d.hint = "a repeat rule's replacement must not match its own pattern again";
        locate(document, subject->text(), candidates.front().span.begin, &d);
        outcome.diagnostics.push_back(std::move(d));
        outcome.failed = true;
        break;
      }
      std::stable_sort(candidates.begin(), candidates.end(),
                       [](const Candidate& a, const Candidate& b) {
                         if (a.span.begin != b.span.begin) return a.span.begin < b.span.begin;
                         return a.order < b.order;
                       });
      std::vector<Edit> edits;
      edits.reserve(candidates.size());
      std::vector<std::pair<const CompiledRule*, Span>> deferring;  // (outer rule, its old span)
      const Candidate* last = nullptr;  // the kept edit reaching furthest
      for (const Candidate& c : candidates) {
        if (last && c.span.begin < last->span.end && c.span.end <= last->span.end &&
            c.span.size() < last->span.size()) {
          // Nesting (a cast inside a cast): the inner edit goes first; the outer one is found
          // again when the phase re-runs on the result.
          --(*hits)[last->rule->id()];
          edits.pop_back();
          deferring.emplace_back(last->rule, last->span);
          ++(*hits)[c.rule->id()];
          edits.push_back(Edit{c.span, c.text, c.rule->id()});
          last = &c;
          continue;
        }
        if (last && c.span.begin < last->span.end) {
          if (c.rule != last->rule) {
            Diagnostic d;
            d.code = codes::k_overlap;
            d.severity = Severity::Error;
            d.rule = c.rule->id();
            d.message = "edit overlaps one by rule " + last->rule->id() + " in phase '" +
                        m_ruleset.phases[p] + "'";
            d.hint = "make the patterns disjoint, or move one rule to another phase";
            locate(document, subject->text(), c.span.begin, &d);
            outcome.diagnostics.push_back(std::move(d));
            outcome.failed = true;
          }
          continue;
        }
        ++(*hits)[c.rule->id()];
        edits.push_back(Edit{c.span, c.text, c.rule->id()});
        last = &c;
      }
      std::size_t new_size = document.text().size();
      for (const Edit& e : edits) new_size += e.text.size() - e.span.size();
      if (!edits.empty() && new_size > max_size) {  // checked before the text is made
        Diagnostic d;
        d.code = codes::k_output_limit;
        d.severity = Severity::Error;
        d.rule = largest_grower(edits);
        d.message = "makes the output larger than " + std::to_string(k_max_growth) +
                    " times the input (" + std::to_string(new_size) + " bytes)";
        d.hint = "a replacement must not multiply the text; a repeat rule's must not match again";
        const auto at = std::find_if(edits.begin(), edits.end(),
                                     [&](const Edit& e) { return e.rule == d.rule; });
        locate(document, subject->text(), at->span.begin, &d);
        outcome.diagnostics.push_back(std::move(d));
        outcome.failed = true;
        too_big = true;
        break;
      }
      subject.reset();
      document = document.with_edits(edits);
      // Where each deferred outer match now stands: its old bounds moved by the edits before
      // them (the edits it contained changed its inside only).
      deferred.clear();
      for (const auto& [rule, old] : deferring) {
        auto moved = [&](std::size_t x) {
          long long delta = 0;
          for (const Edit& e : edits)
            if (e.span.end <= x)
              delta += static_cast<long long>(e.text.size()) - static_cast<long long>(e.span.size());
          return static_cast<std::size_t>(static_cast<long long>(x) + delta);
        };
        deferred.emplace_back(rule, Span{moved(old.begin), moved(old.end)});
      }
      if (!phase.any_repeat && deferred.empty()) break;
    }
  }
  outcome.document = std::move(document);
  return outcome;
}

std::vector<Diagnostic> RuleEngine::scan_leftovers(const Document& document, Scope scope) const {
  std::vector<Diagnostic> out;
  const SourceText* current = nullptr;
  // Which leftover literals the raw text holds, in one pass (falls back to memmem per check).
  std::vector<bool> present;
  if (m_leftover_prefilter) {
    std::vector<int> hits;
    re2::RE2::Set::ErrorInfo error{};
    const re2::StringPiece text(document.text().data(), document.text().size());
    if (m_leftover_prefilter->set.Match(text, &hits, &error) ||
        error.kind == re2::RE2::Set::kNoError) {
      present.assign(m_ruleset.leftovers.size(), false);
      for (int h : hits) {
        for (std::size_t i = 0; i < m_leftover_prefilter->index.size(); ++i) {
          if (m_leftover_prefilter->index[i] == h) present[i] = true;
        }
      }
    }
  }
  std::size_t leftover_index = 0;
  for (const Leftover& lo : m_ruleset.leftovers) {
    const std::size_t li = leftover_index++;
    if (lo.scope != Scope::All && lo.scope != scope) continue;
    const std::string& lit = lo.pattern->required_literal();
    if (!lit.empty()) {
      const bool may_match =
          !present.empty()
              ? present[li]
              : memmem(document.text().data(), document.text().size(), lit.data(), lit.size()) != nullptr;
      if (!may_match) continue;  // cheap: no need to mask a text that cannot contain it
    }
    if (!current) current = &document.current();
    const MatchSubject view{current->code_view(), current->mask().data()};
    PatternMatch m;
    std::size_t from = 0;
    while (lo.pattern->find(view, from, &m)) {
      from = m.span.end;
      Diagnostic d;
      d.code = !lo.code.empty() ? lo.code
               : scope == Scope::Host ? codes::k_leftover_host
                                      : codes::k_leftover_device;
      d.severity = lo.severity;
      d.rule = lo.id;
      d.message = lo.message + " in " + document.name();
      d.hint = lo.hint;
      locate(document, *current, m.span.begin, &d);
      out.push_back(std::move(d));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.line != b.line) return a.line < b.line;
    return a.col < b.col;
  });
  return out;
}

}  // namespace gc2cl
