#include "pipeline/cache_command.h"

#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "pipeline/cache_dir.h"
#include "pipeline/cache_entries.h"
#include "pipeline/cache_limit.h"
#include "pipeline/verify_cap.h"

namespace gc2cl {

namespace fs = std::filesystem;

namespace {

std::string tally_text(const CacheTally& t) {
  return std::to_string(t.entries) + (t.entries == 1 ? " entry, " : " entries, ") + std::to_string(t.bytes) +
         " bytes (" + human_size(t.bytes) + ")";
}

// The top-level entries gc2cl wrote, by kind; `foreign`: those the running binary does not own.
struct TopLevel {
  std::map<CacheKind, CacheTally> all, foreign;
  std::map<CacheKind, std::vector<fs::path>> foreign_paths, paths;
};

TopLevel top_level(const std::string& dir) {
  TopLevel out;
  std::map<CacheKind, std::uint64_t> owners;
  for (CacheKind k : k_cache_kinds) owners[k] = current_owner(k);
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::optional<CacheEntryName> name = parse_cache_entry_name(it->path().filename().string());
    std::error_code sc;
    if (!name || it->is_symlink(sc)) continue;
    const CacheTally t{1, bytes_below(it->path())};
    out.all[name->kind].add(t);
    out.paths[name->kind].push_back(it->path());
    const bool stale = name->leftover ? abandoned_leftover(it->path()) : name->owner != owners[name->kind];
    if (stale) {
      out.foreign[name->kind].add(t);
      out.foreign_paths[name->kind].push_back(it->path());
    }
  }
  return out;
}

std::string info(const CacheInfo& c) {
  std::ostringstream out;
  out << "cache folder: " << c.dir << "\n";
  for (const CacheAreaInfo& a : c.areas) {
    out << "  " << a.name << ": " << tally_text(CacheTally{a.entries, a.bytes});
    if (a.name == "verify") {
      out << "; cap " << c.cap << " bytes (" << human_size(c.cap) << ", GC2CL_CACHE_MAX)";
    } else if (a.foreign_entries > 0) {
      out << "; " << a.foreign_entries << " of other gc2cl binaries or versions";
    }
    out << "\n";
  }
  return out.str();
}

std::string prune(const std::string& dir, std::uint64_t cap) {
  CacheTally freed;
  for (CacheKind k : k_cache_kinds) freed.add(prune_other_owners(dir, k, current_owner(k)));
  CacheTally from_verify;
  const std::string verify = dir + "/verify";
  if (verify_area_tally(verify).bytes > cap) {
    prune_verify_area(verify, cap - cap / 10, &from_verify);
  } else {
    prune_verify_area(verify, ~0ull, &from_verify);  // abandoned leftovers only
  }
  freed.add(from_verify);
  return "gc2cl cache: pruned " + tally_text(freed) + " in " + dir + "\n";
}

std::string clear(const std::string& dir) {
  CacheTally freed;
  const TopLevel top = top_level(dir);
  for (const auto& [kind, paths] : top.paths) {
    for (const fs::path& p : paths) freed.add(remove_cache_entry(p));
  }
  const std::string verify = dir + "/verify";
  std::error_code ec;
  if (!fs::is_symlink(verify, ec)) {  // a verify/ that leads elsewhere is not emptied
    CacheTally from_verify;
    prune_verify_area(verify, 0, &from_verify);
    freed.add(from_verify);
    // The folders the verify area's entries were in, when nothing else is left in them.
    for (fs::directory_iterator it(verify, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code rc;
      if (!it->is_symlink(rc) && it->is_directory(rc) && fs::is_empty(it->path(), rc)) fs::remove(it->path(), rc);
    }
    if (fs::is_directory(verify, ec) && fs::is_empty(verify, ec)) fs::remove(verify, ec);
  }
  return "gc2cl cache: removed " + tally_text(freed) + " from " + dir + "\n";
}

}  // namespace

CacheInfo cache_info(std::uint64_t cap) {
  CacheInfo c;
  c.dir = gc2cl_cache_dir();
  c.cap = cap;
  if (c.dir.empty()) return c;
  const TopLevel top = top_level(c.dir);
  for (CacheKind k : k_cache_kinds) {
    CacheAreaInfo a;
    a.name = cache_kind_name(k);
    if (const auto all = top.all.find(k); all != top.all.end()) a.entries = all->second.entries, a.bytes = all->second.bytes;
    if (const auto f = top.foreign.find(k); f != top.foreign.end()) a.foreign_entries = f->second.entries;
    c.areas.push_back(a);
  }
  const CacheTally v = verify_area_tally(c.dir + "/verify");
  c.areas.push_back({"verify", v.entries, v.bytes, 0});
  return c;
}

CommandResult run_cache(const std::string& action, std::uint64_t cap) {
  CommandResult result;
  const std::string dir = gc2cl_cache_dir();
  if (dir.empty()) {
    result.out = "gc2cl cache: no cache folder (none of GC2CL_CACHE_DIR, XDG_CACHE_HOME, HOME is set)\n";
    return result;
  }
  if (action == "info") result.out = info(cache_info(cap));
  else if (action == "prune") result.out = prune(dir, cap);
  else if (action == "clear") result.out = clear(dir);
  else result.exit_code = k_exit_usage;  // main.cc checks the action first
  return result;
}

}  // namespace gc2cl
