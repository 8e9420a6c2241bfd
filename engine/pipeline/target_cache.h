// A target profile, parsed once: the profile is ~700 bytes of YAML, but yaml-cpp's first parse in
// a process sets up its scanner (~0.9 M instructions, a twentieth of a small export's translation).
// A profile that loaded without errors is kept in the cache folder (cache_dir.h), keyed by its
// path, its bytes and gc2cl's version; any other load, and every error, comes from the YAML.
#pragma once
#include <string>

#include "target_profile.h"

namespace gc2cl {

// load_target_profile(path), from the cache when it holds the profile's current bytes.
TargetLoadResult load_target_profile_cached(const std::string& path);

// The binary form kept in the cache (exposed for tests): decode(encode(p)) gives p back.
std::string encode_target_profile(const TargetProfile& profile);
bool decode_target_profile(const std::string& bytes, TargetProfile* profile);

}  // namespace gc2cl
