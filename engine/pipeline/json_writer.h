// A minimal streaming JSON writer: the report is written by hand rather than built as a DOM so that
// a million-line export's provenance (hundreds of thousands of records) costs next to nothing.
// Callers write object keys in sorted order, so the output is canonical.
#pragma once
#include <string>
#include <string_view>

namespace gc2cl {

class JsonWriter {
 public:
  void reserve(std::size_t n) { m_out.reserve(n); }
  void begin_object() { value_prefix(); m_out += '{'; m_first = true; ++m_depth; }
  void end_object() { --m_depth; close('}'); }
  void begin_array() { value_prefix(); m_out += '['; m_first = true; ++m_depth; }
  void end_array() { --m_depth; close(']'); }
  void key(std::string_view k) {
    separator();
    string_literal(k);
    m_out += ": ";
    m_after_key = true;
  }
  void value(std::string_view s) { value_prefix(); string_literal(s); }
  void value(const std::string& s) { value(std::string_view(s)); }
  void value(const char* s) { value(std::string_view(s)); }
  void value(long long n) { value_prefix(); m_out += std::to_string(n); }
  void value(int n) { value(static_cast<long long>(n)); }
  void value(std::size_t n) { value_prefix(); m_out += std::to_string(n); }
  void value(bool b) { value_prefix(); m_out += b ? "true" : "false"; }
  template <typename T>
  void field(std::string_view k, const T& v) { key(k); value(v); }
  // Appends an already-formatted compact JSON value (one provenance record per line).
  void raw(std::string_view json) { value_prefix(); m_out.append(json.data(), json.size()); }
  static void append_string(std::string* out, std::string_view s) {
    JsonWriter w;
    w.string_literal(s);
    out->append(w.m_out);
  }

  std::string take() { m_out += '\n'; return std::move(m_out); }

 private:
  void separator() {
    if (!m_first) m_out += ',';
    m_out += '\n';
    m_out.append(static_cast<std::size_t>(m_depth) * 2, ' ');
    m_first = false;
  }
  void value_prefix() {
    if (m_after_key) { m_after_key = false; return; }
    if (m_depth > 0) separator();
  }
  void close(char c) {
    if (!m_first) {
      m_out += '\n';
      m_out.append(static_cast<std::size_t>(m_depth) * 2, ' ');
    }
    m_out += c;
    m_first = false;
  }
  void string_literal(std::string_view s) {
    m_out += '"';
    for (unsigned char c : s) {
      switch (c) {
        case '"': m_out += "\\\""; break;
        case '\\': m_out += "\\\\"; break;
        case '\n': m_out += "\\n"; break;
        case '\r': m_out += "\\r"; break;
        case '\t': m_out += "\\t"; break;
        default:
          if (c < 0x20) {
            static const char* hex = "0123456789abcdef";
            m_out += "\\u00";
            m_out += hex[c >> 4];
            m_out += hex[c & 15];
          } else {
            m_out += static_cast<char>(c);
          }
      }
    }
    m_out += '"';
  }
  std::string m_out;
  bool m_first = true;
  bool m_after_key = false;
  int m_depth = 0;
};

}  // namespace gc2cl
