#include "pipeline/target_cache.h"

#include "file_bytes.h"
#include "pipeline/binary_codec.h"
#include "pipeline/cache_dir.h"
#include "pipeline/cache_entries.h"
#include "pipeline/translate.h"

namespace gc2cl {

#if defined(__GLIBCXX__) && defined(__x86_64__)
// A field added to TargetProfile must be encoded below too (and k_format raised).
static_assert(sizeof(TargetProfile) == 184, "TargetProfile changed: update target_cache.cc");
#endif

namespace {

constexpr const char* k_format = "gc2cl-target-profile 1";

std::string cache_path(const std::string& path, const std::string& bytes) {
  const std::uint64_t h = fnv1a(fnv1a(fnv1a(fnv1a(k_fnv_offset, k_format), gc2cl_version()), path), bytes);
  return cache_entry_path(CacheKind::Target, binary_owner(), h, ".profile");
}

}  // namespace

std::string encode_target_profile(const TargetProfile& p) {
  BinaryWriter w;
  w.str(k_format);
  for (const std::string* s : {&p.name, &p.description, &p.opencl_c_version, &p.build_system}) w.str(*s);
  w.num(static_cast<long long>(p.packing));
  for (int n : {p.max_kernel_args, p.max_parameter_size, p.max_work_group_size}) w.num(n);
  for (bool b : {p.fp64, p.int64, p.embedded_profile, p.fp_contract}) w.num(b);
  w.strs(p.build_options);
  return w.take();
}

bool decode_target_profile(const std::string& bytes, TargetProfile* p) {
  BinaryReader in(bytes);
  if (in.str() != k_format) return false;
  for (std::string* s : {&p->name, &p->description, &p->opencl_c_version, &p->build_system}) *s = in.str();
  const int packing = in.small();
  if (packing < static_cast<int>(PackingPolicy::Never) || packing > static_cast<int>(PackingPolicy::Always))
    return false;
  p->packing = static_cast<PackingPolicy>(packing);
  for (int* n : {&p->max_kernel_args, &p->max_parameter_size, &p->max_work_group_size}) *n = in.small();
  for (bool* b : {&p->fp64, &p->int64, &p->embedded_profile, &p->fp_contract}) *b = in.num() != 0;
  p->build_options = in.strs();
  return in.ok() && in.at_end();
}

TargetLoadResult load_target_profile_cached(const std::string& path) {
  std::string bytes;
  const std::string cached = read_file(path, &bytes) ? cache_path(path, bytes) : "";
  std::string stored;
  TargetLoadResult result;
  if (!cached.empty() && read_file(cached, &stored) && decode_target_profile(stored, &result.profile)) {
    result.ok = true;
    return result;
  }
  result = load_target_profile(path);
  if (!cached.empty() && result.ok && write_cache_file(cached, encode_target_profile(result.profile))) {
    wrote_new_cache_entry(CacheKind::Target, binary_owner());
  }
  return result;
}

}  // namespace gc2cl
