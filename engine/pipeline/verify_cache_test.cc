// The verification cache: a hit needs the whole key (not its digest), it can be turned off, a
// .cl's key follows its headers, and a cached host check is redone when a header it read
// changes, a header appears where it would be found first, or a missing header appears.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "pipeline/cl_includes.h"
#include "pipeline/device_identity.h"
#include "pipeline/host_check_cache.h"
#include "pipeline/verify_cache.h"

namespace gc2cl {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("gc2cl-verify-cache-test-" + std::to_string(getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

// Sets (or, with nullptr, removes) a variable for one scope, then puts back what was there.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : m_name(name) {
    const char* old = std::getenv(name);
    m_had = old != nullptr;
    if (m_had) m_old = old;
    set(value);
  }
  ~ScopedEnv() { set(m_had ? m_old.c_str() : nullptr); }
  void set(const char* value) {
    if (value != nullptr) setenv(m_name.c_str(), value, 1);
    else unsetenv(m_name.c_str());
  }

 private:
  std::string m_name, m_old;
  bool m_had = false;
};

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

TEST_CASE("verify cache: a hit needs the stored key byte for byte, not just its digest") {
  TempDir t;
  VerifyCache cache(t.path.string());
  REQUIRE(cache.enabled());
  CHECK_FALSE(cache.lookup("cl", "key A"));
  REQUIRE(cache.store("cl", "key A", "ok\nlog"));
  CHECK(cache.lookup("cl", "key A") == std::optional<std::string>("ok\nlog"));
  // An entry found under B's name that holds A's key (what a digest collision would look like).
  const fs::path dir = t.path / "verify" / "cl";
  fs::copy_file(dir / digest128("key A"), dir / digest128("key B"));
  CHECK_FALSE(cache.lookup("cl", "key B"));
  // A truncated entry is a miss.
  write(dir / digest128("key A"), "gc2cl-verify-entry 1\n100\nkey A");
  CHECK_FALSE(cache.lookup("cl", "key A"));
}

TEST_CASE("verify cache: GC2CL_VERIFY_CACHE=0 turns it off") {
  TempDir t;
  std::optional<ScopedEnv> env_off;
  env_off.emplace("GC2CL_VERIFY_CACHE", "0");
  VerifyCache off(t.path.string());
  env_off.reset();
  CHECK_FALSE(off.enabled());
  CHECK_FALSE(off.store("cl", "k", "v"));
  CHECK_FALSE(off.lookup("cl", "k"));
  CHECK_FALSE(VerifyCache("").enabled());
}

TEST_CASE("verify cache: a .cl's key holds every header its includes reach, in -I order") {
  TempDir t;
  const std::string d1 = (t.path / "d1").string(), d2 = (t.path / "d2").string();
  fs::create_directories(d1);
  write(fs::path(d2) / "a.h", "#include <b.h>\nint a;\n");
  write(fs::path(d2) / "b.h", "int b;\n");
  const std::string text = "  #  include \"a.h\"\n// #include \"not_an_include.h\"\nkernel void k() {}\n";
  auto key = [&] {
    std::string k;
    REQUIRE(append_cl_include_closure(text, {d1, d2}, &k));
    return k;
  };
  const std::string first = key();
  CHECK(first.find("int b;") != std::string::npos);
  CHECK(first.find("not_an_include") == std::string::npos);
  CHECK(key() == first);
  write(fs::path(d2) / "b.h", "int b2;\n");  // a header two levels down changed
  const std::string second = key();
  CHECK(second != first);
  write(fs::path(d1) / "a.h", "int shadow;\n");  // found first now
  CHECK(key() != second);
  std::string k;
  CHECK_FALSE(append_cl_include_closure("#include HEADER_MACRO\n", {d1}, &k));
  CHECK(append_cl_include_closure("#include <opencl-c-base.h>\n", {d1}, &k));
  CHECK(k.find("absent") != std::string::npos);
}

TEST_CASE("verify cache: a recorded device identity holds while the OpenCL environment is unchanged") {
  TempDir t;
  VerifyCache cache(t.path.string());
  ScopedEnv devices("POCL_DEVICES", nullptr);
  CHECK(recorded_device_identity(cache).empty());
  const std::string id = record_device_identity(cache, "platform\ndevice\n");
  CHECK(id.find("names platform\ndevice\n") != std::string::npos);
  CHECK(id.find("object ") != std::string::npos);  // this process's executable at least
  CHECK(recorded_device_identity(cache) == id);
  devices.set("basic");  // another device would build
  CHECK(recorded_device_identity(cache).empty());
  devices.set(nullptr);
  CHECK(recorded_device_identity(cache) == id);
  ScopedEnv pocl_cache("POCL_CACHE_DIR", (t.path / "elsewhere").c_str());  // where binaries go
  CHECK(recorded_device_identity(cache) == id);
}

TEST_CASE("verify cache: the compiler's --version is kept under its path and stat") {
  TempDir t;
  VerifyCache cache(t.path.string());
  CHECK_FALSE(compiler_version(cache, "gc2cl-no-such-compiler").ran);
  const ProcessResult direct = run_process({"c++", "--version"});
  if (!direct.ran) return;
  CHECK(compiler_version(cache, "c++").output == direct.output);  // stored
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(t.path / "verify" / "cxx")) entries += e.is_regular_file();
  CHECK(entries == 1);
  const ProcessResult cached = compiler_version(cache, "c++");
  CHECK(cached.ran);
  CHECK(cached.status == 0);
  CHECK(cached.output == direct.output);
}

TEST_CASE("verify cache: dependency files") {
  const std::vector<std::string> want = {"a.cpp", "/x/b c.h", "d.h"};
  CHECK(parse_depfile("a.o: a.cpp /x/b\\ c.h \\\n d.h\n") == want);
  CHECK(parse_depfile("").empty());
}

TEST_CASE("verify cache: a cached host check is redone when what it read may have changed") {
  if (!run_process({"c++", "--version"}).ran) {
    WARN("no c++: host-check cache not tested");
    return;
  }
  TempDir t;
  VerifyCache cache((t.path / "cache").string());
  const std::string compiler = host_compiler_identity("c++", run_process({"c++", "--version"}).output);
  const fs::path out = t.path / "out", inc = t.path / "inc", late = t.path / "late";
  write(out / "x.cpp", "#include \"h.h\"\n#include <cstddef>\nint f() { return H; }\n");
  write(late / "h.h", "#define H 1\n");
  fs::create_directories(inc);
  const std::vector<std::string> argv = {"c++", "-std=c++17", "-fsyntax-only", "-I", out.string(),
                                         "-I", inc.string(), "-I", late.string(),
                                         (out / "x.cpp").string()};
  auto none = [] { return std::vector<std::string>{}; };
  auto check = [&] {  // one object per run, as translate makes (it remembers what it hashed)
    const HostCheckCache host(cache, compiler);
    return host.check(argv, none, out.string(), (out / "x.cpp").string());
  };
  HostCheckResult r = check();
  CHECK_FALSE(r.cached);
  CHECK(r.process.status == 0);
  r = check();
  CHECK(r.cached);
  CHECK(r.process.status == 0);
  write(late / "h.h", "#define H undeclared_name\n");  // a header it read changed
  r = check();
  CHECK_FALSE(r.cached);
  CHECK(r.process.status != 0);
  CHECK(r.process.output.find("undeclared_name") != std::string::npos);
  r = check();
  CHECK(r.cached);  // a failure is kept too, with its output
  CHECK(r.process.status != 0);
  CHECK(r.process.output.find("undeclared_name") != std::string::npos);
  write(inc / "h.h", "#define H 2\n");  // found before late/h.h now
  r = check();
  CHECK_FALSE(r.cached);
  CHECK(r.process.status == 0);
  // A header found nowhere: the check fails; it is redone once the header exists.
  write(out / "x.cpp", "#include \"sdk_only.h\"\n");
  r = check();
  CHECK_FALSE(r.cached);
  CHECK(r.process.status != 0);
  CHECK(check().cached);
  write(late / "sdk_only.h", "int sdk;\n");
  r = check();
  CHECK_FALSE(r.cached);
  CHECK(r.process.status == 0);
  CHECK(check().cached);
  {
    ScopedEnv cpath("CPATH", inc.string().c_str());  // an include folder from the environment
    CHECK_FALSE(check().cached);
  }
  // Turned off: never cached.
  VerifyCache off("");
  HostCheckCache uncached(off, "c++");
  CHECK_FALSE(uncached.check(argv, none, out.string(), (out / "x.cpp").string()).cached);
  CHECK_FALSE(uncached.check(argv, none, out.string(), (out / "x.cpp").string()).cached);
}

}  // namespace
}  // namespace gc2cl
