// Test support for engine/translate's unit tests: one CUDA TU ("t.cu") split for a target, with
// both documents rendered to text.
#pragma once
#include <catch2/catch.hpp>

#include <string>

#include "cuda_split.h"
#include "structure.h"
#include "target_profile.h"

namespace gc2cl {

inline std::string render_pieces(const SourceText& s, const std::vector<Piece>& pieces) {
  std::string out;
  for (const Piece& p : pieces)
    out += p.kind == Piece::Kind::Copy ? s.bytes().substr(p.source.begin, p.source.size()) : p.text;
  return out;
}

struct Split {
  std::string host;
  std::string device;
  SplitResult result;
};

inline Split split(const std::string& cu, const std::string& target = "pocl-cpu") {
  SourceText src("t.cu", cu);
  const Structure st = scan_structure(src);
  SplitOptions opt;
  opt.relative_path = "t.cu";
  opt.cl_file = "t.cl";
  TargetLoadResult t =
      load_target_profile(std::string(GC2CL_SOURCE_ROOT) + "/rulesets/targets/" + target + ".yaml");
  REQUIRE(t.ok);
  opt.target = t.profile;
  Split s;
  s.result = split_cuda_tu(src, st, opt);
  s.host = render_pieces(src, s.result.host);
  s.device = render_pieces(src, s.result.device);
  return s;
}

}  // namespace gc2cl
