// Out-dir checks and the temp-folder-then-rename writer.
#include "pipeline/out_dir.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "rules/error_codes.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

Diagnostic refuse(const std::string& out_dir, std::string message, std::string hint) {
  Diagnostic d;
  d.code = codes::k_out_refused;
  d.severity = Severity::Error;
  d.file = out_dir;
  d.message = std::move(message);
  d.hint = std::move(hint);
  return d;
}

bool is_within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

fs::path normalised(const std::string& p) {
  std::error_code ec;
  fs::path abs = fs::absolute(p, ec);
  fs::path canon = fs::weakly_canonical(abs, ec);
  return (ec ? abs.lexically_normal() : canon.lexically_normal());
}

// A fresh, unique, empty folder name beside `target`.
std::string unique_sibling(const fs::path& target, const char* tag) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::string templ = (parent / ("." + target.filename().string() + "." + tag + "-XXXXXX")).string();
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (mkdtemp(buf.data()) == nullptr) return "";
  return std::string(buf.data());
}

int fault_after() {
  const char* v = std::getenv("GC2CL_FAULT_WRITE_AFTER");
  return v ? std::atoi(v) : -1;
}

bool write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return false;
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  return !out.fail();
}

}  // namespace

std::vector<Diagnostic> check_out_dir(const std::string& export_dir, const std::string& out_dir,
                                      bool force) {
  std::vector<Diagnostic> out;
  const fs::path exp = normalised(export_dir);
  const fs::path dst = normalised(out_dir);
  if (dst == exp) {
    out.push_back(refuse(out_dir, "the out-dir is the export folder",
                         "the input is never modified: choose another -o"));
  } else if (is_within(dst, exp)) {
    out.push_back(refuse(out_dir, "the out-dir is inside the export folder",
                         "the input is never modified: choose an -o outside it"));
  } else if (is_within(exp, dst)) {
    out.push_back(refuse(out_dir, "the export folder is inside the out-dir",
                         "replacing the out-dir would delete the input: choose another -o"));
  }
  if (!out.empty()) return out;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(out_dir, ec);
  if (!fs::exists(st)) return out;
  if (!fs::is_directory(st)) {
    out.push_back(refuse(out_dir, "the out-dir exists and is not a folder",
                         "remove it or choose another -o"));
    return out;
  }
  const bool empty = fs::is_empty(out_dir, ec);
  const bool made_by_gc2cl = fs::exists(fs::path(out_dir) / "gc2cl-report.json", ec);
  if (!empty && !made_by_gc2cl && !force) {
    out.push_back(refuse(out_dir, "the out-dir exists and was not made by gc2cl",
                         "it holds no gc2cl-report.json; pass --force to replace it"));
  }
  return out;
}

std::vector<Diagnostic> check_side_file(const std::string& export_dir, const std::string& path,
                                        const std::string& option) {
  std::vector<Diagnostic> out;
  if (path.empty()) return out;
  const fs::path exp = normalised(export_dir);
  const fs::path file = normalised(path);
  if (is_within(file, exp)) {
    out.push_back(refuse(path, option + " names a file inside the export folder",
                         "the input is never modified: write it elsewhere"));
    return out;
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    out.push_back(refuse(path, option + " names an existing folder", "give a file name"));
  }
  return out;
}

std::string OutDirWriter::begin(const std::string& out_dir) {
  std::error_code ec;
  m_out_dir = out_dir;
  const fs::path target = fs::path(out_dir).lexically_normal();
  const fs::path named = target.filename().empty() ? target.parent_path() : target;
  m_named = named.string();
  if (!named.parent_path().empty()) fs::create_directories(named.parent_path(), ec);
  m_tmp = unique_sibling(named, "gc2cl-tmp");
  m_fail_after = fault_after();
  m_written = 0;
  if (m_tmp.empty()) return "cannot create a temporary folder beside " + out_dir;
  return "";
}

std::string OutDirWriter::write(const OutputFile& f) {
  if (m_tmp.empty()) return "the output folder was not started";
  std::error_code ec;
  const fs::path path = fs::path(m_tmp) / f.relative_path;
  fs::create_directories(path.parent_path(), ec);
  if ((m_fail_after >= 0 && m_written >= m_fail_after) || !write_bytes(path, f.bytes)) {
    abort();
    return "cannot write " + f.relative_path + " (nothing was written to " + m_out_dir + ")";
  }
  ++m_written;
  return "";
}

std::string OutDirWriter::commit() {
  if (m_tmp.empty()) return "the output folder was not started";
  std::error_code ec;
  const fs::path named(m_named);
  std::string old;
  if (fs::exists(fs::symlink_status(named, ec))) {
    old = unique_sibling(named, "gc2cl-old");
    if (old.empty() || !fs::remove(old, ec) || (fs::rename(named, old, ec), ec)) {
      abort();
      return "cannot move the previous " + m_out_dir + " aside";
    }
  }
  fs::rename(m_tmp, named, ec);
  if (ec) {
    const std::string message = "cannot rename the new output into place: " + ec.message();
    std::error_code ignored;
    if (!old.empty()) fs::rename(old, named, ignored);
    abort();
    return message;
  }
  m_tmp.clear();
  if (!old.empty()) fs::remove_all(old, ec);
  return "";
}

void OutDirWriter::abort() {
  if (m_tmp.empty()) return;
  std::error_code ec;
  fs::remove_all(m_tmp, ec);
  m_tmp.clear();
}

std::string write_out_dir(const std::string& out_dir, const std::vector<OutputFile>& files) {
  OutDirWriter writer;
  std::string error = writer.begin(out_dir);
  for (const OutputFile& f : files) {
    if (!error.empty()) break;
    error = writer.write(f);
  }
  if (error.empty()) error = writer.commit();
  return error;
}

std::string write_file_atomically(const std::string& path, const std::string& bytes) {
  std::error_code ec;
  const fs::path p(path);
  if (!p.parent_path().empty()) fs::create_directories(p.parent_path(), ec);
  const std::string tmp = path + ".gc2cl-tmp-" + std::to_string(::getpid());
  if (!write_bytes(tmp, bytes)) {
    fs::remove(tmp, ec);
    return "cannot write " + path;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return "cannot write " + path;
  }
  return "";
}

}  // namespace gc2cl
