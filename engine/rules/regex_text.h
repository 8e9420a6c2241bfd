// Reading RE2 text without RE2 (cheap, for the prefilters and for a ruleset whose RE2s are built
// on first use): the literals every match must contain, and the names of its capturing groups.
// Each answer is conservative: "" / {} when unsure, never a literal a match could lack.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace gc2cl {

// The literal every match of `re` starts with (after leading \b / ^), "" if none is certain.
std::string literal_prefix(std::string_view re);
// The longest literal run at the top level of `re` that every match contains.
std::string longest_required_literal(std::string_view re);
// Literals one of which every match of `re` contains, {} if no such set is known: the branches'
// literals for `a|b`, else the best of the literal of `re` itself and the sets of its groups that
// must match (not followed by ?, * or {).
std::vector<std::string> literal_alternatives(std::string_view re);
// The length of the shortest of `set` (0 for {}).
std::size_t shortest(const std::vector<std::string>& set);
// Whether `re` turns case folding on anywhere ((?i), (?i:...)): then no literal is certain.
bool folds_case(std::string_view re);
// The names of the capturing groups `(?P<name>...)` / `(?<name>...)` of `re`, in order.
std::vector<std::string> named_groups(std::string_view re);
// `re` with each `(?P<name>` made a plain `(` in *out, and the name of every capturing group in
// order in *names ("" for an unnamed one). RE2 numbers the groups the same either way, and a regex
// without names spares RE2 the Unicode class it builds, once per process, to check them (2.1 M
// instructions, a tenth of a small translation). false where the rewrite could change what RE2
// says: a `(?<name>` group, a name other than [A-Za-z0-9_]+, a name used twice.
bool strip_group_names(std::string_view re, std::string* out, std::vector<std::string>* names);

}  // namespace gc2cl
