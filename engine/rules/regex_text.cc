// Reading RE2 text without RE2: the literals a match must contain, the named groups.
#include "rules/regex_text.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace gc2cl {
namespace {

// Characters that stand for themselves in RE2 when unescaped.
bool is_plain_literal(char c) {
  return std::strchr(".^$|?*+()[]{}\\", c) == nullptr && static_cast<unsigned char>(c) >= 0x20 &&
         static_cast<unsigned char>(c) < 0x7f;
}
bool is_escaped_literal(char c) {
  return std::strchr(".^$|?*+()[]{}\\/-<>#&~,;:=!%'\"@`", c) != nullptr;
}

bool has_top_level_alternation(std::string_view re) {
  int depth = 0;
  bool in_class = false;
  for (std::size_t i = 0; i < re.size(); ++i) {
    char c = re[i];
    if (c == '\\') { ++i; continue; }
    if (in_class) { if (c == ']') in_class = false; continue; }
    if (c == '[') in_class = true;
    else if (c == '(') ++depth;
    else if (c == ')') --depth;
    else if (c == '|' && depth == 0) return true;
  }
  return false;
}

// Reads one literal character at re[i] (plain or escaped); returns its width, 0 if not literal.
std::size_t literal_at(std::string_view re, std::size_t i, char* out) {
  if (i >= re.size()) return 0;
  char c = re[i];
  if (c == '\\') {
    if (i + 1 < re.size() && is_escaped_literal(re[i + 1])) {
      *out = re[i + 1];
      return 2;
    }
    return 0;
  }
  if (is_plain_literal(c)) {
    *out = c;
    return 1;
  }
  return 0;
}

// Where the atom at re[i] ends: an escape (\\Q...\\E whole), a class [...], else one byte.
std::size_t atom_end(std::string_view re, std::size_t i) {
  if (re[i] == '\\') {
    if (i + 1 < re.size() && re[i + 1] == 'Q') {
      const std::size_t end = re.find("\\E", i + 2);
      return end == std::string::npos ? re.size() : end + 2;
    }
    return std::min(i + 2, re.size());
  }
  if (re[i] != '[') return i + 1;
  std::size_t j = i + 1;
  if (j < re.size() && re[j] == '^') ++j;
  if (j < re.size() && re[j] == ']') ++j;  // a leading ']' is literal
  while (j < re.size() && re[j] != ']') {
    if (re[j] == '\\') {
      j += 2;
    } else if (re.compare(j, 2, "[:") == 0 && re.find(":]", j + 2) != std::string::npos) {
      j = re.find(":]", j + 2) + 2;
    } else {
      ++j;
    }
  }
  return std::min(j + 1, re.size());
}

// `re` split at its top-level '|'.
std::vector<std::string_view> top_level_branches(std::string_view re) {
  std::vector<std::string_view> out;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < re.size();) {
    const std::size_t end = atom_end(re, i);
    if (re[i] == '(') ++depth;
    else if (re[i] == ')') --depth;
    else if (re[i] == '|' && depth == 0) {
      out.push_back(re.substr(start, i - start));
      start = end;
    }
    i = end;
  }
  out.push_back(re.substr(start));
  return out;
}

// The longest literal certain to be in every match of `re` (no top-level '|'), "" if none.
std::string best_literal(std::string_view re) {
  std::string a = literal_prefix(re), b = longest_required_literal(re);
  return a.size() >= b.size() ? a : b;
}

}  // namespace

// The literal every match of `re` starts with (after leading \b / ^), "" if none is certain.
std::string literal_prefix(std::string_view re) {
  if (has_top_level_alternation(re)) return "";
  std::size_t i = 0;
  while (true) {
    if (re.compare(i, 2, "\\b") == 0) i += 2;
    else if (i < re.size() && re[i] == '^') i += 1;
    else break;
  }
  std::string out;
  while (i < re.size()) {
    char c;
    std::size_t w = literal_at(re, i, &c);
    if (w == 0) break;
    char next = i + w < re.size() ? re[i + w] : '\0';
    if (next == '?' || next == '*' || next == '{') break;
    out += c;
    i += w;
    if (next == '+') break;
  }
  return out;
}

// The longest literal run at the top level of `re` that every match contains.
std::string longest_required_literal(std::string_view re) {
  if (has_top_level_alternation(re)) return "";
  std::string best, run;
  int depth = 0;
  bool in_class = false;
  auto finish = [&] {
    if (run.size() > best.size()) best = run;
    run.clear();
  };
  for (std::size_t i = 0; i < re.size();) {
    char c = re[i];
    if (in_class) {
      if (c == '\\') { i += 2; continue; }
      if (c == ']') in_class = false;
      ++i;
      continue;
    }
    if (depth == 0) {
      char lit;
      std::size_t w = literal_at(re, i, &lit);
      if (w > 0) {
        char next = i + w < re.size() ? re[i + w] : '\0';
        if (next == '?' || next == '*' || next == '{') {
          finish();
        } else {
          run += lit;
          if (next == '+') finish();
        }
        i += w;
        continue;
      }
    }
    finish();
    if (c == '\\') { i += 2; continue; }
    if (c == '[') in_class = true;
    else if (c == '(') ++depth;
    else if (c == ')') --depth;
    ++i;
  }
  finish();
  return best;
}

// Whether `re` turns case folding on anywhere ((?i), (?i:...)): then no literal is certain.
bool folds_case(std::string_view re) {
  for (std::size_t i = re.find("(?"); i != std::string::npos; i = re.find("(?", i + 2)) {
    for (std::size_t j = i + 2; j < re.size() && (std::isalpha(static_cast<unsigned char>(re[j])) || re[j] == '-'); ++j) {
      if (re[j] == 'i') return true;
    }
  }
  return false;
}

std::size_t shortest(const std::vector<std::string>& set) {
  std::size_t n = std::string::npos;
  for (const std::string& s : set) n = std::min(n, s.size());
  return set.empty() ? 0 : n;
}

// Literals one of which every match of `re` contains, {} if no such set is known: the branches'
// literals for `a|b`, else the best of the literal of `re` itself and the sets of its groups that
// must match (not followed by ?, * or {). Builds on literal_prefix / longest_required_literal.
std::vector<std::string> literal_alternatives(std::string_view re) {
  const std::vector<std::string_view> branches = top_level_branches(re);
  if (branches.size() > 1) {
    std::vector<std::string> out;
    for (std::string_view b : branches) {
      std::vector<std::string> inner = literal_alternatives(b);
      if (inner.empty()) return {};
      out.insert(out.end(), inner.begin(), inner.end());
    }
    return out;
  }
  // Most branches are plain words (atomicAdd): the word itself, without the general readers.
  if (std::all_of(re.begin(), re.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
      })) {
    return re.empty() ? std::vector<std::string>{} : std::vector<std::string>{std::string(re)};
  }
  std::vector<std::string> best;
  if (std::string lit = best_literal(re); !lit.empty()) best = {lit};
  if (re.find('(') == std::string_view::npos) return best;
  int depth = 0;
  std::size_t open = 0;
  for (std::size_t i = 0; i < re.size();) {
    const std::size_t end = atom_end(re, i);
    if (re[i] == '(' && depth++ == 0) open = i;
    if (re[i] == ')' && --depth == 0) {
      const char next = end < re.size() ? re[end] : '\0';
      std::size_t body = open + 1;
      if (re.compare(open, 3, "(?:") == 0) body = open + 3;
      else if (re.compare(open, 4, "(?P<") == 0 || re.compare(open, 3, "(?<") == 0) {
        const std::size_t close = re.find('>', open);
        body = close == std::string_view::npos ? close : close + 1;
      }
      else if (re.compare(open, 2, "(?") == 0) body = std::string::npos;  // flags: not a group
      if (next != '?' && next != '*' && next != '{' && body != std::string::npos && body <= i) {
        std::vector<std::string> inner = literal_alternatives(re.substr(body, i - body));
        if (shortest(inner) > shortest(best)) best = std::move(inner);
      }
    }
    i = end;
  }
  return best;
}

// Skips escapes, \Q...\E and classes with atom_end(), so a '(' there is no group.
std::vector<std::string> named_groups(std::string_view re) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < re.size(); i = atom_end(re, i)) {
    std::size_t name_at = 0;
    if (re.compare(i, 4, "(?P<") == 0) name_at = i + 4;
    else if (re.compare(i, 3, "(?<") == 0) name_at = i + 3;
    if (name_at == 0) continue;
    const std::size_t close = re.find('>', name_at);
    if (close == std::string_view::npos) break;
    out.emplace_back(re.substr(name_at, close - name_at));
  }
  return out;
}

bool strip_group_names(std::string_view re, std::string* out, std::vector<std::string>* names) {
  out->clear();
  names->clear();
  for (std::size_t i = 0; i < re.size();) {
    const std::size_t end = atom_end(re, i);
    if (re[i] != '(') {
      out->append(re.substr(i, end - i));
      i = end;
      continue;
    }
    if (re.compare(i, 4, "(?P<") == 0) {
      const std::size_t close = re.find('>', i + 4);
      if (close == std::string_view::npos || close == i + 4) return false;
      const std::string_view name = re.substr(i + 4, close - (i + 4));
      const bool plain = std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
      });
      if (!plain || std::find(names->begin(), names->end(), name) != names->end()) return false;
      names->emplace_back(name);
      out->push_back('(');
      i = close + 1;
      continue;
    }
    if (re.compare(i, 3, "(?<") == 0) return false;
    if (i + 1 >= re.size() || re[i + 1] != '?') names->emplace_back();  // an unnamed capture
    out->push_back('(');
    i = end;
  }
  return true;
}

}  // namespace gc2cl
