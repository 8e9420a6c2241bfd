// Hunk annotation reads the diff with the hunk line counts, so a removed line that itself starts
// with "--" or "@@" is never mistaken for a header.
#include "review/diff_annotate.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <set>
#include <vector>

namespace gc2cl {
namespace {

struct LineStarts {
  std::vector<std::size_t> starts{0};
  explicit LineStarts(const std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n' && i + 1 < text.size()) starts.push_back(i + 1);
    }
  }
  int line_of(std::size_t offset) const {
    return static_cast<int>(std::upper_bound(starts.begin(), starts.end(), offset) - starts.begin());
  }
  // 1-based inclusive lines a span covers; an empty span covers the line it sits on.
  std::pair<int, int> lines(Span span) const {
    int first = line_of(span.begin);
    int last = span.empty() ? first : line_of(span.end - 1);
    return {first, last};
  }
};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, nl + 1 - start));
    start = nl + 1;
  }
  return lines;
}

bool starts_with(const std::string& s, const char* prefix) {
  return s.compare(0, std::strlen(prefix), prefix) == 0;
}

// "--- a/x.cu\t2024-..." -> "x.cu"; "/dev/null" -> "".
std::string header_path(const std::string& line) {
  std::string path = line.substr(4);
  while (!path.empty() && (path.back() == '\n' || path.back() == '\r')) path.pop_back();
  if (auto tab = path.find('\t'); tab != std::string::npos) path.resize(tab);
  if (path == "/dev/null") return "";
  if (starts_with(path, "a/") || starts_with(path, "b/")) path = path.substr(2);
  return path;
}

bool parse_number(const std::string& s, std::size_t* i, int* value) {
  std::size_t start = *i;
  int v = 0;
  while (*i < s.size() && s[*i] >= '0' && s[*i] <= '9') v = v * 10 + (s[(*i)++] - '0');
  *value = v;
  return *i > start;
}

struct HunkHeader {
  int old_start = 0, old_count = 1, new_start = 0, new_count = 1;
  std::size_t tail = 0;  // offset just past the closing "@@"
};

bool parse_hunk_header(const std::string& line, HunkHeader* h) {
  if (!starts_with(line, "@@ -")) return false;
  std::size_t i = 4;
  if (!parse_number(line, &i, &h->old_start)) return false;
  if (i < line.size() && line[i] == ',') {
    ++i;
    if (!parse_number(line, &i, &h->old_count)) return false;
  }
  if (line.compare(i, 2, " +") != 0) return false;
  i += 2;
  if (!parse_number(line, &i, &h->new_start)) return false;
  if (i < line.size() && line[i] == ',') {
    ++i;
    if (!parse_number(line, &i, &h->new_count)) return false;
  }
  if (line.compare(i, 3, " @@") != 0) return false;
  h->tail = i + 3;
  return true;
}

const ReviewFile* find_source(const ReviewInput& input, const std::string& path) {
  for (const ReviewFile& f : input.files) {
    if (f.source_path == path) return &f;
  }
  return nullptr;
}

const EmittedText* find_output(const ReviewInput& input, const std::string& path,
                               const ReviewFile** owner) {
  for (const ReviewFile& f : input.files) {
    for (const EmittedText& t : f.outputs) {
      if (t.relative_path == path) {
        *owner = &f;
        return &t;
      }
    }
  }
  return nullptr;
}

bool intersects(const std::set<int>& lines, std::pair<int, int> range) {
  auto it = lines.lower_bound(range.first);
  return it != lines.end() && *it <= range.second;
}

}  // namespace

std::string annotate_diff_hunks(const std::string& diff, const ReviewInput& input) {
  std::vector<std::string> lines = split_lines(diff);
  std::string out;
  out.reserve(diff.size() + diff.size() / 8);
  const EmittedText* output = nullptr;
  const ReviewFile* source = nullptr;
  std::string old_path;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (starts_with(line, "--- ") && i + 1 < lines.size() && starts_with(lines[i + 1], "+++ ")) {
      old_path = header_path(line);
      const ReviewFile* owner = nullptr;
      output = find_output(input, header_path(lines[i + 1]), &owner);
      source = owner != nullptr ? owner : find_source(input, old_path);
      out += line;
      out += lines[++i];
      continue;
    }
    HunkHeader h;
    if (!parse_hunk_header(line, &h)) {
      out += line;
      continue;
    }
    // Read the body by its counts, collecting the changed line numbers of each side.
    std::set<int> removed, added;
    int old_line = h.old_start, new_line = h.new_start;
    int old_left = h.old_count, new_left = h.new_count;
    std::size_t j = i + 1;
    for (; j < lines.size() && (old_left > 0 || new_left > 0); ++j) {
      char c = lines[j].empty() ? ' ' : lines[j][0];
      if (c == '-') {
        removed.insert(old_line++);
        --old_left;
      } else if (c == '+') {
        added.insert(new_line++);
        --new_left;
      } else if (c == ' ' || lines[j] == "\n") {
        ++old_line, ++new_line;
        --old_left, --new_left;
      } else if (c != '\\') {
        break;  // malformed: stop reading the body, copy the rest as is
      }
    }
    while (j < lines.size() && starts_with(lines[j], "\\")) ++j;  // "\ No newline at end of file"
    std::set<std::string> rules;
    if (output != nullptr && source != nullptr && source->source_path == old_path) {
      LineStarts src(source->original), dst(output->text);
      for (const ProvenanceEntry& p : output->provenance) {
        if (p.rule.empty()) continue;
        if (intersects(removed, src.lines(p.source)) || intersects(added, dst.lines(p.output))) {
          rules.insert(p.rule);
        }
      }
    } else if (output != nullptr) {
      LineStarts dst(output->text);
      for (const ProvenanceEntry& p : output->provenance) {
        if (!p.rule.empty() && intersects(added, dst.lines(p.output))) rules.insert(p.rule);
      }
    }
    std::string header = line;
    std::string eol;
    while (!header.empty() && (header.back() == '\n' || header.back() == '\r')) {
      eol.insert(eol.begin(), header.back());
      header.pop_back();
    }
    std::string annotation = " [rules: ";
    if (rules.empty()) {
      annotation += "(unattributed)";
    } else {
      bool first = true;
      for (const std::string& r : rules) {
        if (!first) annotation += ", ";
        annotation += r;
        first = false;
      }
    }
    annotation += "]";
    out += header.substr(0, h.tail) + annotation + header.substr(h.tail) + eol;
    for (std::size_t k = i + 1; k < j; ++k) out += lines[k];
    i = j - 1;
  }
  return out;
}

ColorMode color_mode_for(int fd) {
  if (std::getenv("NO_COLOR") != nullptr) return ColorMode::Plain;
  const char* term = std::getenv("TERM");
  if (term != nullptr && std::strcmp(term, "dumb") == 0) return ColorMode::Plain;
  return isatty(fd) ? ColorMode::Ansi : ColorMode::Plain;
}

std::string colorize_diff(const std::string& diff, ColorMode mode) {
  if (mode == ColorMode::Plain) return diff;
  static const char* k_reset = "\x1b[0m";
  std::string out;
  for (const std::string& line : split_lines(diff)) {
    std::string body = line, eol;
    while (!body.empty() && (body.back() == '\n' || body.back() == '\r')) {
      eol.insert(eol.begin(), body.back());
      body.pop_back();
    }
    HunkHeader h;
    if (parse_hunk_header(body, &h)) {
      out += "\x1b[36m" + body.substr(0, h.tail) + k_reset;
      std::size_t close = body.find(']', h.tail);
      if (body.compare(h.tail, 9, " [rules: ") == 0 && close != std::string::npos) {
        out += "\x1b[33m" + body.substr(h.tail, close + 1 - h.tail) + k_reset + body.substr(close + 1);
      } else {
        out += body.substr(h.tail);
      }
    } else if (starts_with(body, "diff ") || starts_with(body, "--- ") ||
               starts_with(body, "+++ ") || starts_with(body, "index ")) {
      out += "\x1b[1m" + body + k_reset;
    } else if (starts_with(body, "-")) {
      out += "\x1b[31m" + body + k_reset;
    } else if (starts_with(body, "+")) {
      out += "\x1b[32m" + body + k_reset;
    } else {
      out += body;
    }
    out += eol;
  }
  return out;
}

}  // namespace gc2cl
