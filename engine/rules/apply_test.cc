// Rule application: phases, overlap errors naming both rules, provenance through two phases,
// repeat, report-only findings, leftovers, and the fixture ruleset's own examples.
#include <catch2/catch.hpp>

#include "rules/apply.h"
#include "rules/examples.h"
#include "rules/rule_yaml.h"

namespace gc2cl {
namespace {

std::unique_ptr<Ruleset> ruleset_from(const std::string& rule_yaml,
                                      std::vector<std::string> phases) {
  RulesetSpec spec;
  spec.name = "t";
  spec.phases = std::move(phases);
  std::vector<Diagnostic> errors;
  read_rule_file("r.yaml", rule_yaml, &spec.rules, &errors);
  RulesetLoadResult r = compile_ruleset(std::move(spec));
  for (const Diagnostic& d : errors) FAIL(format_diagnostic(d));
  for (const Diagnostic& d : r.errors) FAIL(format_diagnostic(d));
  return std::move(r.ruleset);
}

std::string rule(const std::string& id, const std::string& phase, const std::string& pattern,
                 const std::string& replace, const std::string& extra = "") {
  return "  - id: " + id + "\n    phase: " + phase +
         "\n    scope: all\n    status: supported\n    description: d\n    pattern: '" +
         pattern + "'\n    replace: '" + replace + "'\n" + extra;
}

Document doc_of(const std::string& text, const std::string& path = "k.cu") {
  return Document::from_source("k.cl", std::make_shared<const SourceText>(path, text));
}

TEST_CASE("two rules editing overlapping spans: an error naming both") {
  auto rs = ruleset_from("rules:\n" + rule("a/first", "p", "\\bfoo\\(", "bar(") +
                             rule("a/second", "p", "\\(x\\)", "(y)"),
                         {"p"});
  RuleEngine engine(*rs);
  RuleHits hits;
  ApplyOutcome out = engine.apply(doc_of("int v;\nz = foo(x);\n"), Scope::Device, &hits);
  CHECK(out.failed);
  REQUIRE(out.diagnostics.size() == 1);
  CHECK(format_diagnostic(out.diagnostics[0]) ==
        "k.cu:2:8: error[GC2CL-E040] rule a/second: edit overlaps one by rule a/first in phase "
        "'p'\n  hint: make the patterns disjoint, or move one rule to another phase");
}

TEST_CASE("nested matches of two rules of one phase: inner first, then the outer on the result") {
  // A boolean cast around an int cast, each its own rule (neither repeats).
  auto rs = ruleset_from(
      "rules:\n" +
          rule("n/bool", "p", "\\bstatic_cast<boolean_T>${e:parens}", "((boolean_T)((${e}) != 0))") +
          rule("n/cast", "p", "\\bstatic_cast${t:angles}${e:parens}", "((${t})(${e}))",
               "    where: {t: {not_matches: 'boolean_T'}}\n"),
      {"p"});
  RuleHits hits;
  ApplyOutcome out = RuleEngine(*rs).apply(
      doc_of("b = static_cast<boolean_T>(static_cast<int32_T>(x)); c = static_cast<int32_T>(y);"),
      Scope::Device, &hits);
  CHECK_FALSE(out.failed);
  CHECK(out.diagnostics.empty());
  CHECK(out.document.text() ==
        "b = ((boolean_T)((((int32_T)(x))) != 0)); c = ((int32_T)(y));");
  CHECK(hits["n/bool"] == 1);
  CHECK(hits["n/cast"] == 2);
  // Three deep, the int and real casts by one rule: that rule must be `repeat` to reach its own
  // nested match (as the GPU Coder ruleset's cast rules are); the boolean one still goes last.
  auto rs3 = ruleset_from(
      "rules:\n" +
          rule("n/bool", "p", "\\bstatic_cast<boolean_T>${e:parens}", "((boolean_T)((${e}) != 0))") +
          rule("n/cast", "p", "\\bstatic_cast${t:angles}${e:parens}", "((${t})(${e}))",
               "    repeat: true\n    where: {t: {not_matches: 'boolean_T'}}\n"),
      {"p"});
  out = RuleEngine(*rs3).apply(
      doc_of("static_cast<boolean_T>(static_cast<int32_T>(static_cast<real_T>(x)))"), Scope::Device,
      &hits);
  CHECK_FALSE(out.failed);
  CHECK(out.document.text() == "((boolean_T)((((int32_T)(((real_T)(x))))) != 0))");
}

TEST_CASE("the re-run for a nested match touches nothing else: a rule that is not repeat applies once",
          "[apply]") {
  // n/wrap's output matches its own pattern: re-running it over the whole text would wrap twice.
  auto rs = ruleset_from("rules:\n" + rule("n/wrap", "p", "\\bw${e:parens}", "w((${e}))") +
                             rule("n/inner", "p", "\\bk${e:parens}", "K${e}"),
                         {"p"});
  RuleHits hits;
  ApplyOutcome out = RuleEngine(*rs).apply(doc_of("a = w(1); b = w(k(2)); c = w(3);"), Scope::Device, &hits);
  CHECK_FALSE(out.failed);
  CHECK(out.document.text() == "a = w((1)); b = w((K2)); c = w((3));");
  CHECK(hits["n/wrap"] == 3);
}

TEST_CASE("provenance composes across two phases") {
  // Phase 1 rewrites threadIdx.x; phase 2 rewrites what phase 1 wrote and a copied token.
  auto rs = ruleset_from(
      "rules:\n" +
          rule("b/thread", "one", "\\bthreadIdx\\.x", "get_local_id(0)") +
          rule("b/wrap", "two", "\\bget_local_id\\(0\\)", "(int)get_local_id(0)") +
          rule("b/float", "two", "\\bfloat\\b", "real32_T"),
      {"one", "two"});
  RuleEngine engine(*rs);
  RuleHits hits;
  const std::string input = "float f;\nint i = threadIdx.x;\n";
  ApplyOutcome out = engine.apply(doc_of(input), Scope::Device, &hits);
  REQUIRE_FALSE(out.failed);
  const Document& d = out.document;
  CHECK(d.text() == "real32_T f;\nint i = (int)get_local_id(0);\n");
  // Every generated segment: rule, original span, output span.
  std::vector<std::string> gen;
  for (const Segment& s : d.segments()) {
    if (!s.generated) continue;
    gen.push_back(s.rule + " " + input.substr(s.source.begin, s.source.size()) + " -> " +
                  d.text().substr(s.out_begin, s.out_end - s.out_begin));
  }
  CHECK(gen == std::vector<std::string>{"b/float float -> real32_T",
                                        "b/wrap threadIdx.x -> (int)get_local_id(0)"});
  // A copied byte after the edits still maps to its original offset.
  std::size_t src = 0;
  const std::size_t out_semicolon = d.text().rfind(';');
  REQUIRE(d.source_offset(out_semicolon, &src));
  CHECK(src == input.rfind(';'));
  CHECK(hits == RuleHits{{"b/thread", 1}, {"b/wrap", 1}, {"b/float", 1}});
}

TEST_CASE("provenance of translator pieces: generated text keeps its source span") {
  auto original = std::make_shared<const SourceText>("k.cu", "AAAA threadIdx.x BBBB");
  std::vector<Piece> pieces = {Piece::copy(Span{0, 5}),
                               Piece::generated(Span{5, 16}, "threadIdx.x", "generator/x"),
                               Piece::copy(Span{16, 21})};
  Document doc = Document::from_pieces("k.cl", original, pieces);
  auto rs = ruleset_from("rules:\n" + rule("b/thread", "one", "\\bthreadIdx\\.x", "gid()"), {"one"});
  RuleHits hits;
  ApplyOutcome out = RuleEngine(*rs).apply(doc, Scope::Device, &hits);
  CHECK(out.document.text() == "AAAA gid() BBBB");
  const Segment& s = out.document.segments()[1];
  CHECK(s.rule == "b/thread");
  CHECK(s.source.begin == 5);
  CHECK(s.source.end == 16);
}

TEST_CASE("repeat rules reapply until nothing matches, and stop at 32 passes") {
  auto rs = ruleset_from(
      "rules:\n" + rule("c/cast", "p", "\\bstatic_cast${t:angles}${e:parens}", "((${t})(${e}))",
                        "    repeat: true\n"),
      {"p"});
  RuleHits hits;
  ApplyOutcome out = RuleEngine(*rs).apply(
      doc_of("y = static_cast<int>(static_cast<float>(static_cast<double>(x)));"), Scope::Device,
      &hits);
  CHECK_FALSE(out.failed);
  CHECK(out.document.text() == "y = ((int)(((float)(((double)(x))))));");
  CHECK(hits["c/cast"] == 3);

  auto loop = ruleset_from("rules:\n" + rule("c/grow", "p", "\\ba\\b", "(a)", "    repeat: true\n"),
                           {"p"});
  out = RuleEngine(*loop).apply(doc_of("a"), Scope::Device, &hits);
  CHECK(out.failed);
  REQUIRE(out.diagnostics.size() == 1);
  CHECK(out.diagnostics[0].code == "GC2CL-E041");
  CHECK(out.diagnostics[0].rule == "c/grow");
}

TEST_CASE("a rule that multiplies the text is stopped at the size limit, named") {
  // Doubling on every pass: 2^32 times the input long before the repeat limit.
  auto twice = ruleset_from("rules:\n" + rule("c/double", "p", "\\ba\\b", "a a", "    repeat: true\n"),
                            {"p"});
  RuleHits hits;
  ApplyOutcome out = RuleEngine(*twice).apply(doc_of("x = a;"), Scope::Device, &hits);
  CHECK(out.failed);
  REQUIRE(out.diagnostics.size() == 1);
  CHECK(out.diagnostics[0].code == "GC2CL-E045");
  CHECK(out.diagnostics[0].rule == "c/double");
  CHECK(out.diagnostics[0].message.find("larger than 32 times the input") != std::string::npos);
  // A big but bounded growth (one pass, 3x) is fine.
  auto three = ruleset_from("rules:\n" + rule("c/three", "p", "\\bb\\b", "bbb", ""), {"p"});
  out = RuleEngine(*three).apply(doc_of("b b b"), Scope::Device, &hits);
  CHECK_FALSE(out.failed);
  CHECK(out.document.text() == "bbb bbb bbb");
}

TEST_CASE("an unmapped value is an error at the hole") {
  auto rs = ruleset_from("rules:\n" + rule("d/axis", "p", "\\bthreadIdx\\.${a}", "lid(${a|dim})",
                                           "    maps: {dim: {x: \"0\"}}\n"),
                         {"p"});
  RuleHits hits;
  ApplyOutcome out = RuleEngine(*rs).apply(doc_of("threadIdx.x + threadIdx.w"), Scope::Device, &hits);
  CHECK(out.failed);
  REQUIRE(out.diagnostics.size() == 1);
  CHECK(format_diagnostic(out.diagnostics[0]) ==
        "k.cu:1:25: error[GC2CL-E042] rule d/axis: 'w' is not in map 'dim'\n"
        "  hint: add it under maps: dim, or narrow the pattern");
}

TEST_CASE("scope, where conditions and report-only rules") {
  auto rs = ruleset_from(
      "rules:\n"
      "  - id: e/host-only\n    phase: p\n    scope: host\n    status: supported\n"
      "    description: d\n    pattern: 'cudaFree'\n    replace: 'gc2cl_free'\n"
      "  - id: e/cond\n    phase: p\n    scope: device\n    status: supported\n"
      "    description: d\n    pattern: '\\bfabs${a:parens}'\n    replace: 'fabs_ok(${a})'\n"
      "    where: {a: {not_matches: '.*\\bint\\b.*'}}\n"
      "  - id: e/report\n    phase: p\n    scope: device\n    status: unsupported\n"
      "    description: d\n    pattern: '\\b__ballot_sync\\b'\n    message: no ballot\n"
      "    hint: rewrite the reduction\n    code: GC2CL-W205\n",
      {"p"});
  RuleHits hits;
  ApplyOutcome out = RuleEngine(*rs).apply(
      doc_of("cudaFree(p); fabs(x); fabs((int)y);\n  m = __ballot_sync(1, c);"), Scope::Device,
      &hits);
  CHECK(out.document.text() == "cudaFree(p); fabs_ok(x); fabs((int)y);\n  m = __ballot_sync(1, c);");
  REQUIRE(out.diagnostics.size() == 1);
  CHECK(format_diagnostic(out.diagnostics[0]) ==
        "k.cu:2:7: warning[GC2CL-W205] rule e/report: no ballot\n  hint: rewrite the reduction");
  CHECK(hits == RuleHits{{"e/host-only", 0}, {"e/cond", 1}, {"e/report", 1}});
}

TEST_CASE("rules that opt in see preprocessor lines; others never do") {
  auto rs = ruleset_from(
      "rules:\n"
      "  - id: f/inc\n    phase: p\n    scope: host\n    status: supported\n    description: d\n"
      "    sees: [preprocessor]\n    pattern: '#include \"cuda_runtime.h\"'\n"
      "    replace: '#include \"opencl_helper.h\"'\n" +
          rule("f/name", "p", "cuda_runtime", "XX"),
      {"p"});
  RuleHits hits;
  ApplyOutcome out = RuleEngine(*rs).apply(doc_of("#include \"cuda_runtime.h\"\nint cuda_runtime;\n"),
                                           Scope::Host, &hits);
  CHECK(out.document.text() == "#include \"opencl_helper.h\"\nint XX;\n");
}

TEST_CASE("leftover scan: located in the original file, never in comments") {
  RulesetSpec spec;
  spec.phases = {"p"};
  auto rs = std::move(compile_ruleset(spec).ruleset);
  RuleEngine engine(*rs);
  const std::string src = "// threadIdx.x\nint i = threadIdx.x + blockDim.y;\nk<<<1, 2>>>(a);\n";
  auto device = engine.scan_leftovers(doc_of(src), Scope::Device);
  std::vector<std::string> lines;
  for (const Diagnostic& d : device) lines.push_back(format_diagnostic(d));
  const std::string hint = "\n  hint: no rule translated this; see rulesets/README.md, \"Leftover scan\"";
  CHECK(lines == std::vector<std::string>{
                     "k.cu:2:9: warning[GC2CL-W301] rule leftover/threadIdx: CUDA builtin "
                     "'threadIdx' left in k.cl" + hint,
                     "k.cu:2:23: warning[GC2CL-W301] rule leftover/blockDim: CUDA builtin "
                     "'blockDim' left in k.cl" + hint,
                     "k.cu:3:2: warning[GC2CL-W301] rule leftover/launch: kernel launch '<<<' "
                     "left in k.cl" + hint,
                     "k.cu:3:9: warning[GC2CL-W301] rule leftover/launch-end: kernel launch "
                     "'>>>' left in k.cl" + hint});
  auto host = engine.scan_leftovers(doc_of(src), Scope::Host);
  REQUIRE(host.size() == 1);
  CHECK(host[0].code == "GC2CL-W302");
  CHECK(host[0].rule == "leftover/launch");
}

TEST_CASE("the fixture ruleset's examples all pass, and zero examples fail the run") {
  RulesetLoadResult r = load_ruleset(GC2CL_SOURCE_ROOT "/engine/rules/testdata/mini", {});
  REQUIRE(r.ok());
  ExampleRun run = run_rule_examples(*r.ruleset);
  for (const Diagnostic& d : run.failures) INFO(format_diagnostic(d));
  CHECK(run.ran == 16);
  CHECK(run.failed == 0);
  CHECK(run.ok());

  RulesetSpec empty;
  empty.dir = "empty";
  empty.phases = {"p"};
  ExampleRun none = run_rule_examples(*compile_ruleset(empty).ruleset);
  CHECK_FALSE(none.ok());
  REQUIRE(none.failures.size() == 1);
  CHECK(format_diagnostic(none.failures[0]) ==
        "empty: error[GC2CL-E044]: no rule examples ran\n  hint: add examples: and untouched: to "
        "the rules; a test that tests nothing fails");
}

TEST_CASE("a failing example is reported with its location and both texts") {
  auto rs = ruleset_from("rules:\n" + rule("g/x", "p", "\\bfoo\\b", "bar") +
                             "    examples:\n      - input: 'foo;'\n        expect: 'baz;'\n",
                         {"p"});
  ExampleRun run = run_rule_examples(*rs);
  CHECK(run.ran == 1);
  REQUIRE(run.failures.size() == 1);
  CHECK(format_diagnostic(run.failures[0]) ==
        "r.yaml:10:9: error[GC2CL-E043] rule g/x: example failed: output differs: got \"bar;\", "
        "expected \"baz;\"");
}

}  // namespace
}  // namespace gc2cl

namespace gc2cl {
namespace {

TEST_CASE("inside: restricts matches to kernels, device functions or host functions") {
  const std::string text =
      "static __device__ float helper(float v) { return fabs(v); }\n"
      "static __global__ void k(float *x) { x[0] = fabs(x[0]); }\n"
      "void host(float *y) { y[0] = fabs(y[0]); }\n"
      "float g = fabs(1.0f);\n";
  auto run = [&](const std::string& inside) {
    auto rs = ruleset_from("rules:\n" + rule("h/fabs", "p", "\\bfabs\\b", "FABS",
                                             "    inside: " + inside + "\n"),
                           {"p"});
    RuleHits hits;
    return RuleEngine(*rs).apply(doc_of(text), Scope::Device, &hits).document.text();
  };
  CHECK(run("kernel") ==
        "static __device__ float helper(float v) { return fabs(v); }\n"
        "static __global__ void k(float *x) { x[0] = FABS(x[0]); }\n"
        "void host(float *y) { y[0] = fabs(y[0]); }\n"
        "float g = fabs(1.0f);\n");
  CHECK(run("device_function") ==
        "static __device__ float helper(float v) { return FABS(v); }\n"
        "static __global__ void k(float *x) { x[0] = fabs(x[0]); }\n"
        "void host(float *y) { y[0] = fabs(y[0]); }\n"
        "float g = fabs(1.0f);\n");
  CHECK(run("host_function") ==
        "static __device__ float helper(float v) { return fabs(v); }\n"
        "static __global__ void k(float *x) { x[0] = fabs(x[0]); }\n"
        "void host(float *y) { y[0] = FABS(y[0]); }\n"
        "float g = fabs(1.0f);\n");
}

}  // namespace
}  // namespace gc2cl
