// Myers' linear-space diff (the "middle snake" divide and conquer) over interned lines.
#include "pipeline/unified_diff.h"

#include <string_view>
#include <unordered_map>
#include <vector>

namespace gc2cl {
namespace {

struct Lines {
  std::vector<std::string_view> text;  // each line including its '\n' (the last may lack it)
};

Lines split_lines(const std::string& s) {
  Lines out;
  std::size_t b = 0;
  while (b < s.size()) {
    std::size_t e = s.find('\n', b);
    e = e == std::string::npos ? s.size() : e + 1;
    out.text.emplace_back(s.data() + b, e - b);
    b = e;
  }
  return out;
}

class Differ {
 public:
  Differ(const std::vector<int>& a, const std::vector<int>& b)
      : m_a(a), m_b(b), m_keep_a(a.size(), false), m_keep_b(b.size(), false) {
    const std::size_t max = a.size() + b.size() + 2;
    m_vf.assign(2 * max + 1, 0);
    m_vb.assign(2 * max + 1, 0);
    m_offset = static_cast<long>(max);
  }
  void run() { diff(0, static_cast<long>(m_a.size()), 0, static_cast<long>(m_b.size())); }
  const std::vector<bool>& keep_a() const { return m_keep_a; }
  const std::vector<bool>& keep_b() const { return m_keep_b; }

 private:
  // Marks the common lines of a[a0,a1) and b[b0,b1).
  void diff(long a0, long a1, long b0, long b1) {
    while (a0 < a1 && b0 < b1 && m_a[a0] == m_b[b0]) {
      m_keep_a[a0++] = true;
      m_keep_b[b0++] = true;
    }
    while (a0 < a1 && b0 < b1 && m_a[a1 - 1] == m_b[b1 - 1]) {
      m_keep_a[--a1] = true;
      m_keep_b[--b1] = true;
    }
    if (a0 == a1 || b0 == b1) return;
    long x, y, u, v;
    middle_snake(a0, a1, b0, b1, &x, &y, &u, &v);
    for (long i = x; i < u; ++i) {
      m_keep_a[i] = true;
      m_keep_b[y + (i - x)] = true;
    }
    if (x == a0 && y == b0 && u == a1 && v == b1) return;  // cannot split further (all matched)
    diff(a0, x, b0, y);
    diff(u, a1, v, b1);
  }

  void middle_snake(long a0, long a1, long b0, long b1, long* sx, long* sy, long* ex, long* ey) {
    const long n = a1 - a0, m = b1 - b0;
    const long delta = n - m;
    const bool odd = (delta & 1) != 0;
    const long dmax = (n + m + 1) / 2;
    long* vf = m_vf.data() + m_offset;
    long* vb = m_vb.data() + m_offset;
    vf[1] = 0;
    vb[1] = 0;
    for (long d = 0; d <= dmax; ++d) {
      for (long k = -d; k <= d; k += 2) {
        long x = (k == -d || (k != d && vf[k - 1] < vf[k + 1])) ? vf[k + 1] : vf[k - 1] + 1;
        long y = x - k;
        const long x0 = x, y0 = y;
        while (x < n && y < m && m_a[a0 + x] == m_b[b0 + y]) { ++x; ++y; }
        vf[k] = x;
        if (odd && k - delta >= -(d - 1) && k - delta <= d - 1 && x + vb[delta - k] >= n) {
          *sx = a0 + x0; *sy = b0 + y0; *ex = a0 + x; *ey = b0 + y;
          return;
        }
      }
      for (long k = -d; k <= d; k += 2) {
        long x = (k == -d || (k != d && vb[k - 1] < vb[k + 1])) ? vb[k + 1] : vb[k - 1] + 1;
        long y = x - k;
        const long x0 = x, y0 = y;
        while (x < n && y < m && m_a[a1 - 1 - x] == m_b[b1 - 1 - y]) { ++x; ++y; }
        vb[k] = x;
        if (!odd && delta - k >= -d && delta - k <= d && x + vf[delta - k] >= n) {
          *sx = a1 - x; *sy = b1 - y; *ex = a1 - x0; *ey = b1 - y0;
          return;
        }
      }
    }
    *sx = a0; *sy = b0; *ex = a0; *ey = b0;  // unreachable for non-empty ranges
  }

  const std::vector<int>& m_a;
  const std::vector<int>& m_b;
  std::vector<bool> m_keep_a, m_keep_b;
  std::vector<long> m_vf, m_vb;
  long m_offset = 0;
};

std::string range(std::size_t start, std::size_t count) {
  // Unified-diff ranges: 1-based start; an empty range names the line before it.
  std::size_t first = count == 0 ? start : start + 1;
  if (count == 1) return std::to_string(first);
  return std::to_string(first) + "," + std::to_string(count);
}

void emit_line(std::string* out, char tag, std::string_view line) {
  *out += tag;
  out->append(line.data(), line.size());
  if (line.empty() || line.back() != '\n') *out += "\n\\ No newline at end of file\n";
}

}  // namespace

std::string unified_diff(const std::string& old_text, const std::string& new_text,
                         const std::string& old_label, const std::string& new_label, int context) {
  if (old_text == new_text) return "";
  Lines a = split_lines(old_text), b = split_lines(new_text);
  std::unordered_map<std::string_view, int> ids;
  std::vector<int> ia, ib;
  for (auto sv : a.text) ia.push_back(ids.emplace(sv, static_cast<int>(ids.size())).first->second);
  for (auto sv : b.text) ib.push_back(ids.emplace(sv, static_cast<int>(ids.size())).first->second);
  Differ differ(ia, ib);
  differ.run();
  // Edit script: sequence of (tag, line index) with ' ' common, '-' deleted, '+' inserted.
  struct Op { char tag; std::size_t ai, bi; };
  std::vector<Op> ops;
  std::size_t i = 0, j = 0;
  while (i < a.text.size() || j < b.text.size()) {
    if (i < a.text.size() && !differ.keep_a()[i]) { ops.push_back({'-', i, j}); ++i; }
    else if (j < b.text.size() && !differ.keep_b()[j]) { ops.push_back({'+', i, j}); ++j; }
    else { ops.push_back({' ', i, j}); ++i; ++j; }
  }
  std::string out = "--- " + old_label + "\n+++ " + new_label + "\n";
  const std::size_t ctx = static_cast<std::size_t>(context);
  std::size_t k = 0;
  while (k < ops.size()) {
    while (k < ops.size() && ops[k].tag == ' ') ++k;
    if (k == ops.size()) break;
    std::size_t start = k >= ctx ? k - ctx : 0;
    // Extend the hunk while changes are within 2*ctx common lines of each other.
    std::size_t end = k;
    std::size_t last_change = k;
    while (end < ops.size()) {
      if (ops[end].tag != ' ') last_change = end;
      else if (end - last_change > 2 * ctx) break;
      ++end;
    }
    end = std::min(ops.size(), last_change + ctx + 1);
    std::size_t a_count = 0, b_count = 0;
    for (std::size_t t = start; t < end; ++t) {
      if (ops[t].tag != '+') ++a_count;
      if (ops[t].tag != '-') ++b_count;
    }
    out += "@@ -" + range(ops[start].ai, a_count) + " +" + range(ops[start].bi, b_count) + " @@\n";
    for (std::size_t t = start; t < end; ++t) {
      const Op& op = ops[t];
      emit_line(&out, op.tag, op.tag == '+' ? b.text[op.bi] : a.text[op.ai]);
    }
    k = end;
  }
  return out;
}

}  // namespace gc2cl
