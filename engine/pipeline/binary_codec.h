// The binary form of the cache folder's parsed files (ruleset_cache.h, target_cache.h): numbers,
// strings, lists and spec locations written in order, read back with every length checked
// against what is left, so a truncated or foreign file reads as "not ok", never out of bounds.
#pragma once
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "rules/rule_spec.h"

namespace gc2cl {

class BinaryWriter {
 public:
  void num(long long n) { m_out.append(reinterpret_cast<const char*>(&n), sizeof n); }
  void str(const std::string& s) {
    num(static_cast<long long>(s.size()));
    m_out += s;
  }
  void strs(const std::vector<std::string>& v) {
    num(static_cast<long long>(v.size()));
    for (const std::string& s : v) str(s);
  }
  void loc(const SpecLocation& l) {
    str(l.file);
    num(l.line);
    num(l.col);
  }
  void locs(const std::map<std::string, SpecLocation>& m) {
    num(static_cast<long long>(m.size()));
    for (const auto& [k, l] : m) {
      str(k);
      loc(l);
    }
  }
  std::string take() { return std::move(m_out); }

 private:
  std::string m_out;
};

class BinaryReader {
 public:
  explicit BinaryReader(const std::string& in) : m_in(in) {}
  bool ok() const { return m_ok; }
  bool at_end() const { return m_pos == m_in.size(); }
  long long num() {
    long long n = 0;
    if (m_pos + sizeof n > m_in.size()) return fail();
    std::memcpy(&n, m_in.data() + m_pos, sizeof n);
    m_pos += sizeof n;
    return n;
  }
  int small() {
    const long long n = num();
    return n >= -(1LL << 31) && n < (1LL << 31) ? static_cast<int>(n) : fail();
  }
  std::size_t count() {
    const long long n = num();
    return n >= 0 && static_cast<std::size_t>(n) <= m_in.size() - m_pos ? static_cast<std::size_t>(n) : fail();
  }
  std::string str() {
    const std::size_t n = count();
    if (!m_ok) return "";
    std::string s = m_in.substr(m_pos, n);
    m_pos += n;
    return s;
  }
  std::vector<std::string> strs() {
    std::vector<std::string> v(count());
    for (std::string& s : v) s = str();
    return v;
  }
  SpecLocation loc() {
    SpecLocation l;
    l.file = str();
    l.line = small();
    l.col = small();
    return l;
  }
  std::map<std::string, SpecLocation> locs() {
    std::map<std::string, SpecLocation> m;
    for (std::size_t i = count(); m_ok && i > 0; --i) {
      std::string k = str();
      m.emplace_hint(m.end(), std::move(k), loc());  // written in the map's order: no search
    }
    return m;
  }

 private:
  int fail() {
    m_ok = false;
    m_pos = m_in.size();
    return 0;
  }
  const std::string& m_in;
  std::size_t m_pos = 0;
  bool m_ok = true;
};

}  // namespace gc2cl
