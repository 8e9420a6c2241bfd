// The validated-ruleset marker: an empty-ish file in the cache folder (cache_dir.h) saying "every
// RE2 of the ruleset with these exact bytes was built by this gc2cl binary and this RE2 library,
// without an error". With it a run may build each RE2 only when a document needs it
// (RegexBuild::OnFirstUse): compiling all of them was ~27% of a small translation. Without it
// (first run, a changed rule file, another binary) every RE2 is built at load, so a bad regex is
// still an error at load, naming file:line and the rule. GC2CL_LAZY_RULES=0 turns it off.
#pragma once
#include <cstdint>
#include <string>

namespace gc2cl {

// The marker for the ruleset whose bytes hash to `ruleset_key` (every YAML file's path and
// bytes); "" when markers are off (no cache folder, or GC2CL_LAZY_RULES=0).
std::string validated_marker_path(std::uint64_t ruleset_key);

bool validated_marker_present(const std::string& path);
void write_validated_marker(const std::string& path);

// FNV-1a of what identifies the running gc2cl and its RE2: gc2cl's version, and each file's
// device, inode, size and mtime.
std::uint64_t binary_identity(std::uint64_t h);

}  // namespace gc2cl
