#include "pipeline/ruleset_cache.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>

#include "file_bytes.h"
#include "pipeline/binary_codec.h"
#include "pipeline/cache_dir.h"
#include "pipeline/cache_entries.h"
#include "pipeline/ruleset_validated.h"
#include "pipeline/translate.h"

namespace gc2cl {

namespace fs = std::filesystem;

#if defined(__GLIBCXX__) && defined(__x86_64__)
// A field added to these structs must be encoded below too (and k_format raised).
static_assert(sizeof(RuleSpec) == 640, "RuleSpec changed: update encode/decode in ruleset_cache.cc");
static_assert(sizeof(LeftoverSpec) == 312, "LeftoverSpec changed: update ruleset_cache.cc");
static_assert(sizeof(RulesetSpec) == 264, "RulesetSpec changed: update ruleset_cache.cc");
#endif

namespace {

constexpr const char* k_format = "gc2cl-ruleset-spec 1";

void encode_rule(BinaryWriter& w, const RuleSpec& r) {
  for (const std::string* s : {&r.id, &r.phase, &r.scope, &r.status, &r.description, &r.note, &r.pattern,
                               &r.replace, &r.inside, &r.message, &r.hint, &r.severity, &r.code}) {
    w.str(*s);
  }
  w.num(r.has_replace);
  w.num(r.repeat);
  w.num(static_cast<long long>(r.maps.size()));
  for (const auto& [name, map] : r.maps) {
    w.str(name);
    w.num(static_cast<long long>(map.size()));
    for (const auto& [from, to] : map) {
      w.str(from);
      w.str(to);
    }
  }
  w.num(static_cast<long long>(r.where.size()));
  for (const ConditionSpec& c : r.where) {
    w.str(c.hole);
    w.str(c.matches);
    w.str(c.not_matches);
    w.loc(c.where);
  }
  w.strs(r.sees);
  w.num(static_cast<long long>(r.examples.size()));
  for (const ExampleSpec& e : r.examples) {
    w.str(e.input);
    w.str(e.expect);
    w.num(e.untouched);
    w.loc(e.where);
  }
  w.loc(r.where_rule);
  w.locs(r.key_locations);
}

void decode_rule(BinaryReader& in, RuleSpec* r) {
  for (std::string* s : {&r->id, &r->phase, &r->scope, &r->status, &r->description, &r->note, &r->pattern,
                         &r->replace, &r->inside, &r->message, &r->hint, &r->severity, &r->code}) {
    *s = in.str();
  }
  r->has_replace = in.num() != 0;
  r->repeat = in.num() != 0;
  for (std::size_t i = in.count(); in.ok() && i > 0; --i) {
    auto& map = r->maps[in.str()];
    for (std::size_t j = in.count(); in.ok() && j > 0; --j) {
      std::string from = in.str();
      map[from] = in.str();
    }
  }
  r->where.resize(in.count());
  for (ConditionSpec& c : r->where) {
    c.hole = in.str();
    c.matches = in.str();
    c.not_matches = in.str();
    c.where = in.loc();
  }
  r->sees = in.strs();
  r->examples.resize(in.count());
  for (ExampleSpec& e : r->examples) {
    e.input = in.str();
    e.expect = in.str();
    e.untouched = in.num() != 0;
    e.where = in.loc();
  }
  r->where_rule = in.loc();
  r->key_locations = in.locs();
}

// Every *.yaml below `root` as the loader walks it (symlinked folders not followed), sorted.
std::vector<fs::path> yaml_below(const fs::path& root) {
  std::vector<fs::path> out;
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::none, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".yaml") out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The key of the ruleset's current bytes (every YAML file's path and bytes, and gc2cl's version);
// false when a file cannot be read.
bool ruleset_key(const std::string& ruleset_dir, std::uint64_t* key) {
  std::uint64_t h = fnv1a(k_fnv_offset, k_format);
  h = fnv1a(h, gc2cl_version());
  h = fnv1a(h, ruleset_dir);
  for (const fs::path& p : yaml_below(ruleset_dir)) {
    std::string bytes;
    if (!read_file(p.string(), &bytes)) return false;
    h = fnv1a(fnv1a(h, p.string()), bytes);
  }
  *key = h;
  return true;
}

// The cache file for the ruleset whose bytes have key `key`; "" when nothing is cached.
std::string cache_path(std::uint64_t key) {
  return cache_entry_path(CacheKind::Ruleset, binary_owner(), key, ".bin");
}

// The key covers the files below the ruleset folder only: rule folders outside it are not cached.
bool rule_dirs_inside(const RulesetSpec& spec) {
  for (const std::string& d : spec.rule_dirs) {
    const fs::path rel = fs::path(d).lexically_normal();
    if (rel.is_absolute() || rel.empty() || *rel.begin() == "..") return false;
  }
  return true;
}

}  // namespace

std::string encode_ruleset_spec(const RulesetSpec& spec) {
  BinaryWriter w;
  w.str(k_format);
  for (const std::string* s : {&spec.dir, &spec.name, &spec.description, &spec.default_target}) w.str(*s);
  w.strs(spec.phases);
  w.strs(spec.rule_dirs);
  w.loc(spec.where_phases);
  w.num(static_cast<long long>(spec.leftovers.size()));
  for (const LeftoverSpec& lo : spec.leftovers) {
    for (const std::string* s : {&lo.id, &lo.scope, &lo.pattern, &lo.message, &lo.hint, &lo.code, &lo.severity}) {
      w.str(*s);
    }
    w.loc(lo.where);
    w.locs(lo.key_locations);
  }
  w.num(static_cast<long long>(spec.rules.size()));
  for (const RuleSpec& r : spec.rules) encode_rule(w, r);
  return w.take();
}

bool decode_ruleset_spec(const std::string& bytes, RulesetSpec* spec) {
  BinaryReader in(bytes);
  if (in.str() != k_format) return false;
  for (std::string* s : {&spec->dir, &spec->name, &spec->description, &spec->default_target}) *s = in.str();
  spec->phases = in.strs();
  spec->rule_dirs = in.strs();
  spec->where_phases = in.loc();
  spec->leftovers.resize(in.count());
  for (LeftoverSpec& lo : spec->leftovers) {
    for (std::string* s : {&lo.id, &lo.scope, &lo.pattern, &lo.message, &lo.hint, &lo.code, &lo.severity}) {
      *s = in.str();
    }
    lo.where = in.loc();
    lo.key_locations = in.locs();
  }
  spec->rules.resize(in.count());
  for (RuleSpec& r : spec->rules) decode_rule(in, &r);
  return in.ok() && in.at_end();
}

RulesetLoadResult load_ruleset_cached(const std::string& ruleset_dir,
                                      const std::vector<std::string>& extra_rule_dirs, bool cacheable) {
  std::uint64_t key = 0;
  const bool keyed = cacheable && extra_rule_dirs.empty() && ruleset_key(ruleset_dir, &key);
  const std::string path = keyed ? cache_path(key) : "";
  const std::string marker = keyed ? validated_marker_path(key) : "";
  const RegexBuild build = validated_marker_present(marker) ? RegexBuild::OnFirstUse : RegexBuild::Now;
  // Only a load that built every RE2 without an error, and whose holes read the same without RE2,
  // vouches for these bytes.
  auto vouch = [&](const RulesetLoadResult& r) {
    if (build == RegexBuild::Now && r.ok() && r.parse_agrees) write_validated_marker(marker);
  };
  std::string bytes;
  RulesetSpec spec;
  if (!path.empty() && read_file(path, &bytes) && decode_ruleset_spec(bytes, &spec) && rule_dirs_inside(spec)) {
    RulesetLoadResult result = compile_ruleset(std::move(spec), build);
    vouch(result);
    return result;
  }
  RulesetReadResult read = read_ruleset_spec(ruleset_dir, extra_rule_dirs);
  if (!path.empty() && read.errors.empty() && rule_dirs_inside(read.spec)) {
    if (write_cache_file(path, encode_ruleset_spec(read.spec))) {
      wrote_new_cache_entry(CacheKind::Ruleset, binary_owner());
    }
  }
  // The key covers the files below the ruleset folder only; a ruleset that read with errors has
  // every error reported, its RE2s' included.
  const bool vouchable = read.errors.empty() && rule_dirs_inside(read.spec);
  RulesetLoadResult result = compile_ruleset(std::move(read.spec), vouchable ? build : RegexBuild::Now);
  if (vouchable) vouch(result);
  if (!read.errors.empty()) {  // as load_ruleset
    read.errors.insert(read.errors.end(), result.errors.begin(), result.errors.end());
    result.errors = std::move(read.errors);
    result.ruleset.reset();
  }
  return result;
}

}  // namespace gc2cl
