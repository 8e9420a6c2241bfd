// Renders ReviewInput as one HTML page. Each text is drawn line by line; a changed span becomes an
// <a class="c"> on each line it covers, linked to its row in the file's change table, which links to
// the rule and to both sides. Nested spans (a later phase rewriting generated text) show the
// innermost edit.
#include "review/review_html.h"
#include "review/verify_section.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace gc2cl {
namespace {

// One highlighted edit in one (file, output) pair.
struct Change {
  std::string rule;     // "" for a change found by the line diff fallback (no provenance)
  Span source;
  Span output;
};

struct LineIndex {
  std::vector<std::size_t> starts;
  explicit LineIndex(const std::string& text) {
    starts.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n' && i + 1 < text.size()) starts.push_back(i + 1);
    }
  }
  int line_of(std::size_t offset) const {
    auto it = std::upper_bound(starts.begin(), starts.end(), offset);
    return static_cast<int>(it - starts.begin());
  }
};

std::size_t utf8_sequence_length(const std::string& s, std::size_t i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char c = byte(i);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  if (n == 2 && c < 0xC2) return 0;                        // overlong
  if (n == 3 && c == 0xE0 && byte(i + 1) < 0xA0) return 0;  // overlong
  if (n == 3 && c == 0xED && byte(i + 1) >= 0xA0) return 0; // surrogate
  if (n == 4 && c == 0xF0 && byte(i + 1) < 0x90) return 0;  // overlong
  if (n == 4 && (c > 0xF4 || (c == 0xF4 && byte(i + 1) >= 0x90))) return 0;
  return n;
}

void append_escaped(std::string* out, const std::string& text, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end;) {
    char c = text[i];
    switch (c) {
      case '&': *out += "&amp;"; ++i; continue;
      case '<': *out += "&lt;"; ++i; continue;
      case '>': *out += "&gt;"; ++i; continue;
      case '"': *out += "&quot;"; ++i; continue;
      case '\'': *out += "&#39;"; ++i; continue;
      default: break;
    }
    auto u = static_cast<unsigned char>(c);
    if (u < 0x20 && c != '\t' && c != '\n') {
      // Control bytes (a CR of CRLF included) shown visibly rather than dropped.
      static const char k_hex[] = "0123456789ABCDEF";
      *out += "<span class=\"ctl\">\\x";
      *out += k_hex[u >> 4];
      *out += k_hex[u & 0xF];
      *out += "</span>";
      ++i;
      continue;
    }
    std::size_t n = utf8_sequence_length(text, i);
    if (n == 0) {
      *out += "&#xFFFD;";
      ++i;
      continue;
    }
    out->append(text, i, n);
    i += n;
  }
}

std::string esc(const std::string& text) {
  std::string out;
  append_escaped(&out, text, 0, text.size());
  return out;
}

// The fallback when an output has no provenance but differs: a line LCS, grouped into runs of
// changed lines. Large files that would make the table too big become one change.
std::vector<Change> line_diff_changes(const std::string& a, const std::string& b) {
  auto split = [](const std::string& text) {
    std::vector<Span> lines;
    std::size_t start = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') {
        lines.push_back({start, i + 1});
        start = i + 1;
      }
    }
    if (start < text.size()) lines.push_back({start, text.size()});
    return lines;
  };
  std::vector<Span> la = split(a), lb = split(b);
  std::size_t n = la.size(), m = lb.size();
  if (n * m > 4'000'000) return {Change{"", {0, a.size()}, {0, b.size()}}};
  auto line_eq = [&](std::size_t i, std::size_t j) {
    return la[i].size() == lb[j].size() &&
           a.compare(la[i].begin, la[i].size(), b, lb[j].begin, lb[j].size()) == 0;
  };
  std::vector<std::vector<int>> lcs(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t j = m; j-- > 0;) {
      lcs[i][j] = line_eq(i, j) ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    }
  }
  std::vector<Change> changes;
  std::size_t i = 0, j = 0;
  auto offset_a = [&](std::size_t k) { return k < n ? la[k].begin : a.size(); };
  auto offset_b = [&](std::size_t k) { return k < m ? lb[k].begin : b.size(); };
  while (i < n || j < m) {
    if (i < n && j < m && line_eq(i, j)) {
      ++i;
      ++j;
      continue;
    }
    std::size_t i0 = i, j0 = j;
    while ((i < n || j < m) && !(i < n && j < m && line_eq(i, j))) {
      if (j >= m || (i < n && lcs[i + 1][j] >= lcs[i][j + 1])) {
        ++i;
      } else {
        ++j;
      }
    }
    changes.push_back(Change{"", {offset_a(i0), offset_a(i)}, {offset_b(j0), offset_b(j)}});
  }
  return changes;
}

std::vector<Change> changes_for(const ReviewFile& file, const EmittedText& output) {
  std::vector<Change> changes;
  for (const ProvenanceEntry& p : output.provenance) {
    if (p.rule.empty()) continue;  // plain copies carry no rule: not an edit
    changes.push_back(Change{p.rule, p.source, p.output});
  }
  if (changes.empty() && output.text != file.original) {
    changes = line_diff_changes(file.original, output.text);
  }
  return changes;
}

// What the pane draws for each byte: the index of the innermost change covering it, or -1.
std::vector<int> innermost_cover(std::size_t size, const std::vector<Span>& spans) {
  std::vector<int> cover(size, -1);
  std::vector<std::size_t> order(spans.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  // Largest first, so smaller (inner) spans overwrite; ties keep the later record on top.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return spans[x].size() > spans[y].size(); });
  for (std::size_t k : order) {
    for (std::size_t i = spans[k].begin; i < spans[k].end && i < size; ++i) {
      cover[i] = static_cast<int>(k);
    }
  }
  return cover;
}

struct RuleTable {
  std::map<std::string, std::size_t> index;
  const std::vector<RuleInfo>* rules = nullptr;
  const RuleInfo* find(const std::string& id) const {
    auto it = index.find(id);
    return it == index.end() ? nullptr : &(*rules)[it->second];
  }
  std::string anchor(const std::string& id) const {
    auto it = index.find(id);
    return it == index.end() ? "" : "r" + std::to_string(it->second);
  }
  std::string colour_class(const std::string& id) const {
    if (id.empty()) return "k-none";
    auto it = index.find(id);
    std::size_t n = it == index.end() ? 0 : it->second;
    return "k" + std::to_string(n % 8);
  }
};

std::string change_title(const RuleTable& rules, const Change& change) {
  if (change.rule.empty()) return "changed (no provenance recorded)";
  std::string title = "rule " + change.rule;
  if (const RuleInfo* info = rules.find(change.rule)) {
    if (!info->description.empty()) title += ": " + info->description;
  }
  return title;
}

// Diagnostics shown in a pane's gutter, by line.
using LineNotes = std::map<int, std::vector<const Diagnostic*>>;

// Draws one text as numbered lines. `side` is 's' (original) or 'o' (output); `spans` are the
// changes' spans on this side.
void render_pane(std::string* out, const std::string& pane_id, const std::string& text,
                 const std::vector<Change>& changes, char side, const std::string& change_prefix,
                 const RuleTable& rules, const LineNotes& notes) {
  std::vector<Span> spans;
  for (const Change& c : changes) spans.push_back(side == 's' ? c.source : c.output);
  std::vector<int> cover = innermost_cover(text.size(), spans);
  // Empty spans (insertions on the source side, deletions on the output side) become markers.
  std::multimap<std::size_t, std::size_t> markers;
  for (std::size_t k = 0; k < spans.size(); ++k) {
    if (spans[k].empty()) markers.emplace(spans[k].begin, k);
  }
  std::vector<bool> id_written(changes.size(), false);
  auto open_change = [&](std::size_t k, bool marker) {
    const Change& c = changes[k];
    std::string cid = change_prefix + std::to_string(k);
    *out += "<a class=\"c ";
    *out += rules.colour_class(c.rule);
    if (marker) *out += " mk";
    *out += "\" href=\"#" + cid + "\" data-c=\"" + cid + "\"";
    if (!id_written[k]) {
      *out += " id=\"" + cid + side + "\"";
      id_written[k] = true;
    }
    *out += " title=\"" + esc(change_title(rules, c)) + "\">";
  };
  auto put_markers = [&](std::size_t offset) {
    auto range = markers.equal_range(offset);
    for (auto it = range.first; it != range.second; ++it) {
      open_change(it->second, true);
      *out += side == 's' ? "&#x2038;" : "&#x232B;";  // caret: inserted here; erase: deleted here
      *out += "</a>";
    }
  };

  *out += "<div class=\"pane\" id=\"" + pane_id + "\">";
  std::size_t line_start = 0;
  int line = 1;
  while (line_start < text.size() || (line == 1 && text.empty())) {
    std::size_t line_end = text.find('\n', line_start);
    std::size_t content_end = line_end == std::string::npos ? text.size() : line_end;
    std::string lid = pane_id + "-L" + std::to_string(line);
    auto note = notes.find(line);
    *out += "<div class=\"l";
    if (note != notes.end()) *out += " dg";
    *out += "\" id=\"" + lid + "\"><a class=\"n\" href=\"#" + lid + "\"";
    if (note != notes.end()) {
      std::string title;
      for (const Diagnostic* d : note->second) {
        if (!title.empty()) title += "\n";
        title += std::string(d->severity == Severity::Error     ? "error"
                             : d->severity == Severity::Warning ? "warning"
                                                                : "note") +
                 "[" + d->code + "] " + d->message;
      }
      *out += " title=\"" + esc(title) + "\"";
    }
    *out += ">" + std::to_string(line) + "</a><code>";
    std::size_t i = line_start;
    while (i < content_end) {
      put_markers(i);
      int k = cover[i];
      std::size_t j = i + 1;
      while (j < content_end && cover[j] == k && markers.count(j) == 0) ++j;
      if (k >= 0) open_change(static_cast<std::size_t>(k), false);
      append_escaped(out, text, i, j);
      if (k >= 0) *out += "</a>";
      i = j;
    }
    put_markers(content_end);
    if (line_end != std::string::npos && line_end + 1 == text.size()) put_markers(text.size());
    *out += "</code></div>\n";
    if (line_end == std::string::npos) break;
    line_start = line_end + 1;
    ++line;
  }
  *out += "</div>";
}

const char* severity_word(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

const char k_style[] = R"CSS(
:root{--bg:#fff;--fg:#1b1f23;--mut:#6a737d;--line:#e1e4e8;--hl:#fff5b1}
*{box-sizing:border-box}
body{margin:0;font:14px/1.45 system-ui,-apple-system,"Segoe UI",sans-serif;color:var(--fg);background:var(--bg)}
header{padding:12px 20px;background:#24292e;color:#fff}
header h1{margin:0;font-size:18px}
header .sub{color:#d1d5da;font-size:13px}
main{padding:12px 20px}
h2{font-size:16px;margin:22px 0 8px;border-bottom:1px solid var(--line);padding-bottom:4px}
h3{font-size:14px;margin:14px 0 6px;font-family:ui-monospace,monospace}
table{border-collapse:collapse;margin:4px 0 10px;font-size:13px}
#verify .ok{color:#1a7f37;font-weight:600}#verify .bad{color:#b3261e;font-weight:600}
th,td{border:1px solid var(--line);padding:3px 8px;text-align:left;vertical-align:top}
th{background:#f6f8fa}
.num{text-align:right}
.cards{display:flex;gap:12px;flex-wrap:wrap}
.card{border:1px solid var(--line);border-radius:6px;padding:8px 14px;min-width:130px}
.card b{display:block;font-size:20px}
.card span{color:var(--mut);font-size:12px}
.sev-error{color:#b31d28;font-weight:600}.sev-warning{color:#b08800;font-weight:600}.sev-note{color:#0366d6}
.pair{display:grid;grid-template-columns:minmax(0,1fr) minmax(0,1fr);gap:8px}
.pair>div{min-width:0}
.pair .head{font:12px ui-monospace,monospace;color:var(--mut);padding:2px 4px}
.pane{border:1px solid var(--line);max-height:70vh;overflow:auto;font:12px/1.5 ui-monospace,SFMono-Regular,Menlo,monospace;background:#fafbfc}
.l{display:flex;white-space:pre}
.l:target{background:var(--hl)}
.l.dg{box-shadow:inset 4px 0 #d73a49}
.n{flex:0 0 3.5em;text-align:right;padding-right:8px;color:var(--mut);text-decoration:none;user-select:none;border-right:1px solid var(--line);margin-right:6px}
.l.dg .n{color:#b31d28;font-weight:700}
code{font:inherit;white-space:pre}
a.c{color:inherit;text-decoration:none;border-radius:2px}
a.c.mk{font-weight:700;color:#b31d28}
a.c.sel,a.c:target{outline:2px solid #0366d6}
.k0{background:#dbedff}.k1{background:#e6ffed}.k2{background:#fff5b1}.k3{background:#f5e0ff}
.k4{background:#ffe3d0}.k5{background:#d9f7f5}.k6{background:#ffdce0}.k7{background:#e8e8ff}.k-none{background:#eee}
.rule-id{font-family:ui-monospace,monospace}
tr:target{background:var(--hl)}
.muted{color:var(--mut)}
.ctl{color:var(--mut)}
details summary{cursor:pointer;color:var(--mut);margin:4px 0}
nav{display:flex;flex-wrap:wrap;gap:2px 10px}
nav a{font-family:ui-monospace,monospace;font-size:12px}
)CSS";

// Clicking a change selects every piece of it on both sides; nothing else needs script. The
// counts written on <html> let a headless-browser test see that the page parsed and ran.
const char k_script[] = R"JS(
(function(){var d=document.documentElement.dataset;
  d.files=document.querySelectorAll('section.file').length;
  d.changes=document.querySelectorAll('tr.change').length;
  d.diagnostics=document.querySelectorAll('tr.diag').length;
  d.overflow=document.documentElement.scrollWidth>window.innerWidth?'yes':'no';})();
document.addEventListener('click',function(e){
  var a=e.target.closest('a.c'); if(!a) return;
  document.querySelectorAll('a.c.sel').forEach(function(x){x.classList.remove('sel');});
  document.querySelectorAll('a.c[data-c="'+a.dataset.c+'"]').forEach(function(x){x.classList.add('sel');});
});
)JS";

}  // namespace

std::string html_escape(const std::string& text) { return esc(text); }

std::string render_review_html(const ReviewInput& input) {
  RuleTable rules;
  rules.rules = &input.rules;
  for (std::size_t i = 0; i < input.rules.size(); ++i) rules.index[input.rules[i].id] = i;

  // Where a diagnostic's path jumps to: the first pane drawing that text (lines can be targeted),
  // else the file's section.
  struct Target {
    std::string id;
    bool has_lines = false;
  };
  std::map<std::string, Target> pane_of_path;
  std::vector<std::vector<std::vector<Change>>> all_changes(input.files.size());
  for (std::size_t f = 0; f < input.files.size(); ++f) {
    const ReviewFile& file = input.files[f];
    std::string fid = "f" + std::to_string(f);
    if (file.outputs.empty()) pane_of_path.emplace(file.source_path, Target{fid + "s", true});
    for (std::size_t o = 0; o < file.outputs.size(); ++o) {
      std::string pid = fid + "o" + std::to_string(o);
      all_changes[f].push_back(changes_for(file, file.outputs[o]));
      if (all_changes[f].back().empty()) {
        pane_of_path.emplace(file.outputs[o].relative_path, Target{pid, false});
        continue;
      }
      pane_of_path.emplace(file.source_path, Target{pid + "s", true});
      pane_of_path.emplace(file.outputs[o].relative_path, Target{pid + "o", true});
    }
    pane_of_path.emplace(file.source_path, Target{fid, false});
  }
  std::map<std::string, LineNotes> notes_by_path;
  for (const Diagnostic& d : input.diagnostics) {
    if (!d.file.empty() && d.line > 0) notes_by_path[d.file][d.line].push_back(&d);
  }
  auto notes_for = [&](const std::string& path) {
    auto it = notes_by_path.find(path);
    return it == notes_by_path.end() ? LineNotes{} : it->second;
  };
  auto location_link = [&](const std::string& file, int line) {
    std::string text = esc(file) + (line > 0 ? ":" + std::to_string(line) : "");
    auto pane = pane_of_path.find(file);
    if (pane == pane_of_path.end() || file.empty()) return text;
    std::string target = pane->second.id;
    if (pane->second.has_lines && line > 0) target += "-L" + std::to_string(line);
    return "<a class=\"loc\" href=\"#" + target + "\">" + text + "</a>";
  };
  auto rule_link = [&](const std::string& id) {
    if (id.empty()) return std::string("<span class=\"muted\">(none)</span>");
    std::string anchor = rules.anchor(id);
    if (anchor.empty()) return "<span class=\"rule-id\">" + esc(id) + "</span>";
    return "<a class=\"rule-id\" href=\"#" + anchor + "\">" + esc(id) + "</a>";
  };

  std::size_t translated = 0, unsupported = 0;
  for (const KernelRecord& k : input.kernels) {
    if (k.status == "translated") ++translated;
    else if (k.status == "unsupported") ++unsupported;
  }
  std::size_t fired = 0;
  for (const RuleInfo& r : input.rules) fired += r.hits > 0 ? 1 : 0;
  std::size_t by_severity[3] = {0, 0, 0};
  for (const Diagnostic& d : input.diagnostics) ++by_severity[static_cast<int>(d.severity)];
  std::size_t emitted = 0;
  for (const ReviewFile& f : input.files) emitted += f.outputs.size();

  std::string out;
  out.reserve(1 << 16);
  std::string title = "gc2cl review" + (input.export_name.empty() ? "" : ": " + input.export_name);
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"generator\" content=\"" + esc(input.tool_name + " " + input.tool_version) +
         "\">\n";
  // No network: the policy forbids every fetch, so a stray reference fails loudly in a browser.
  out += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
         "style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:\">\n";
  out += "<title>" + esc(title) + "</title>\n<style>" + k_style + "</style>\n</head>\n<body>\n";
  out += "<header><h1>" + esc(title) + "</h1><div class=\"sub\">" + esc(input.tool_name) + " " +
         esc(input.tool_version) + (input.target.empty() ? "" : " &middot; target " + esc(input.target)) +
         "</div></header>\n<main>\n";

  out += "<section id=\"summary\"><h2>Summary</h2><div class=\"cards\">";
  auto card = [&](const std::string& id, std::size_t value, const std::string& label) {
    out += "<div class=\"card\" id=\"" + id + "\"><b>" + std::to_string(value) + "</b><span>" + label +
           "</span></div>";
  };
  card("sum-files", input.files.size(), "source files");
  card("sum-emitted", emitted, "files emitted");
  card("sum-kernels-translated", translated, "kernels translated");
  card("sum-kernels-unsupported", unsupported, "kernels unsupported");
  card("sum-rules-fired", fired, "rules fired of " + std::to_string(input.rules.size()));
  card("sum-errors", by_severity[2], "errors");
  card("sum-warnings", by_severity[1], "warnings");
  out += "</div>\n<nav>";
  for (std::size_t f = 0; f < input.files.size(); ++f) {
    out += "<a href=\"#f" + std::to_string(f) + "\">" + esc(input.files[f].source_path) + "</a>";
  }
  out += "</nav></section>\n";
  if (!input.verify_report_json.empty()) out += render_verify_section(input.verify_report_json);

  out += "<section id=\"diagnostics\"><h2>Diagnostics (" + std::to_string(input.diagnostics.size()) +
         ")</h2>";
  if (input.diagnostics.empty()) {
    out += "<p class=\"muted\">None.</p>";
  } else {
    out += "<table><tr><th>severity</th><th>code</th><th>location</th><th>rule</th><th>message</th>"
           "</tr>\n";
    for (std::size_t i = 0; i < input.diagnostics.size(); ++i) {
      const Diagnostic& d = input.diagnostics[i];
      std::string loc = location_link(d.file, d.line);
      if (d.col > 0 && d.line > 0) loc += ":" + std::to_string(d.col);
      out += "<tr class=\"diag\" id=\"d" + std::to_string(i) + "\"><td class=\"sev-" +
             severity_word(d.severity) + "\">" + severity_word(d.severity) + "</td><td>" + esc(d.code) +
             "</td><td>" + loc + "</td><td>" + rule_link(d.rule) + "</td><td>" + esc(d.message) +
             (d.hint.empty() ? "" : "<br><span class=\"muted\">hint: " + esc(d.hint) + "</span>") +
             "</td></tr>\n";
    }
    out += "</table>";
  }
  out += "</section>\n";

  out += "<section id=\"kernels\"><h2>Kernels (" + std::to_string(input.kernels.size()) + ")</h2>";
  if (input.kernels.empty()) {
    out += "<p class=\"muted\">None.</p>";
  } else {
    out += "<table><tr><th>kernel</th><th>CUDA name</th><th>defined at</th><th>status</th>"
           "<th>.cl</th><th class=\"num\">args</th><th class=\"num\">bytes</th><th>packed</th>"
           "</tr>\n";
    for (const KernelRecord& k : input.kernels) {
      out += "<tr class=\"kernel\"><td class=\"rule-id\">" + esc(k.name) + "</td><td class=\"rule-id\">" +
             esc(k.cuda_name) + "</td><td>" + location_link(k.file, k.line) + "</td><td>" +
             esc(k.status) + (k.reason.empty() ? "" : ": " + esc(k.reason)) + "</td><td>" +
             esc(k.cl_file) + "</td><td class=\"num\">" + std::to_string(k.param_count) +
             (k.original_param_count != 0 && k.original_param_count != k.param_count
                  ? " (was " + std::to_string(k.original_param_count) + ")"
                  : "") +
             "</td><td class=\"num\">" + std::to_string(k.param_bytes) + "</td><td>" +
             (k.packed ? "yes" : "no") + (k.exceeds_target_limits ? ", <b>exceeds target limits</b>" : "") +
             "</td></tr>\n";
    }
    out += "</table>";
  }
  out += "</section>\n";

  out += "<section id=\"rules\"><h2>Rules (" + std::to_string(fired) + " of " +
         std::to_string(input.rules.size()) + " fired)</h2>";
  // Fired rules first; the ones that never fired (often most of a ruleset) folded away below.
  auto rule_rows = [&](bool fired_rows) {
    out += "<table><tr><th>rule</th><th>status</th><th class=\"num\">hits</th><th>description</th>"
           "</tr>\n";
    for (std::size_t i = 0; i < input.rules.size(); ++i) {
      const RuleInfo& r = input.rules[i];
      if ((r.hits > 0) != fired_rows) continue;
      std::string desc = r.description;
      if (!r.message.empty()) desc += (desc.empty() ? "" : " — ") + r.message;
      out += "<tr class=\"rule" + std::string(r.hits == 0 ? " muted" : "") + "\" id=\"r" +
             std::to_string(i) + "\"><td class=\"rule-id\"><span class=\"c " +
             rules.colour_class(r.id) + "\">" + esc(r.id) + "</span></td><td>" + esc(r.status) +
             "</td><td class=\"num\">" + std::to_string(r.hits) + "</td><td>" + esc(desc) +
             "</td></tr>\n";
    }
    out += "</table>";
  };
  rule_rows(true);
  if (fired < input.rules.size()) {
    out += "<details id=\"rules-never-fired\"><summary>" + std::to_string(input.rules.size() - fired) +
           " rules never fired</summary>";
    rule_rows(false);
    out += "</details>";
  }
  out += "</section>\n";

  for (std::size_t f = 0; f < input.files.size(); ++f) {
    const ReviewFile& file = input.files[f];
    std::string fid = "f" + std::to_string(f);
    out += "<section class=\"file\" id=\"" + fid + "\" data-path=\"" + esc(file.source_path) +
           "\"><h2>" + esc(file.source_path) +
           (file.kind.empty() ? "" : " <span class=\"muted\">(" + esc(file.kind) + ")</span>") + "</h2>";
    if (file.outputs.empty()) {
      out += "<p class=\"muted\">Not emitted.</p>";
      render_pane(&out, fid + "s", file.original, {}, 's', fid + "x", rules,
                  notes_for(file.source_path));
    }
    for (std::size_t o = 0; o < file.outputs.size(); ++o) {
      const EmittedText& output = file.outputs[o];
      const std::vector<Change>& changes = all_changes[f][o];
      std::string pid = fid + "o" + std::to_string(o);
      out += "<h3>" + esc(file.source_path) + " &rarr; " + esc(output.relative_path) + "</h3>";
      if (changes.empty()) {
        out += "<p class=\"muted\" id=\"" + pid + "\">Copied unchanged.</p>";
        continue;
      }
      std::string prefix = pid + "c";
      out += "<div class=\"pair\"><div><div class=\"head\">" + esc(file.source_path) +
             " (original)</div>";
      render_pane(&out, pid + "s", file.original, changes, 's', prefix, rules,
                  notes_for(file.source_path));
      out += "</div><div><div class=\"head\">" + esc(output.relative_path) + " (translation)</div>";
      render_pane(&out, pid + "o", output.text, changes, 'o', prefix, rules,
                  notes_for(output.relative_path));
      out += "</div></div>\n";

      LineIndex src_lines(file.original), out_lines(output.text);
      out += "<table class=\"changes\"><tr><th>#</th><th>rule</th><th>original</th>"
             "<th>translation</th><th>provenance</th></tr>\n";
      for (std::size_t k = 0; k < changes.size(); ++k) {
        const Change& c = changes[k];
        std::string cid = prefix + std::to_string(k);
        int sl = src_lines.line_of(c.source.begin), ol = out_lines.line_of(c.output.begin);
        out += "<tr class=\"change\" id=\"" + cid + "\"><td>" + std::to_string(k + 1) + "</td><td>" +
               (c.rule.empty() ? "<span class=\"muted\">(no provenance)</span>" : rule_link(c.rule)) +
               "</td><td><a href=\"#" + cid + "s\">line " + std::to_string(sl) +
               "</a></td><td><a href=\"#" + cid + "o\">line " + std::to_string(ol) +
               "</a></td><td class=\"muted\">bytes " + std::to_string(c.source.begin) + "&ndash;" +
               std::to_string(c.source.end) + " &rarr; " + std::to_string(c.output.begin) +
               "&ndash;" + std::to_string(c.output.end) + "</td></tr>\n";
      }
      out += "</table>\n";
    }
    out += "</section>\n";
  }
  out += "</main>\n<script>" + std::string(k_script) + "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace gc2cl
