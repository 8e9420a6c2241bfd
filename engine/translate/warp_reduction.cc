#include "translate/warp_reduction.h"

#include <re2/re2.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <memory>
#include <mutex>
#include <set>

#include "translate/code_search.h"

namespace gc2cl {
namespace {

// The scratch arrays are `ulong`: one lane holds any scalar GPU Coder reduces.
bool fits_a_lane(const std::string& type) {
  static const std::set<std::string> k_scalars = {
      "real_T", "real32_T", "real64_T", "double", "float", "boolean_T", "bool", "char",
      "signed char", "unsigned char", "short", "unsigned short", "int", "unsigned int", "unsigned",
      "long", "unsigned long", "long long", "unsigned long long", "int8_T", "uint8_T", "int16_T",
      "uint16_T", "int32_T", "uint32_T", "int64_T", "uint64_T", "char_T", "byte_T"};
  return k_scalars.count(type) != 0;
}

// The parameters are `names`, each with the same prefix: "" for GPU Coder's MATLAB functions,
// the chart's ("c5_") in the copies Stateflow emits (c5_threadGroupReduction(c5_val, ...)).
bool names_are(const Function& f, std::initializer_list<const char*> names, std::string* prefix) {
  if (f.params.size() != names.size() || names.size() == 0) return false;
  const std::string first = *names.begin();
  const std::string& got = f.params[0].name;
  if (got.size() < first.size() || got.compare(got.size() - first.size(), first.size(), first) != 0)
    return false;
  *prefix = got.substr(0, got.size() - first.size());
  std::size_t i = 0;
  for (const char* n : names)
    if (f.params[i].name != *prefix + n || f.params[i++].pointer_depth != 0) return false;
  return true;
}

// The names GPU Coder's reduction helpers use for their parameters and locals; a chart's copy
// spells each with the chart's prefix.
const char* const k_helper_names[] = {"val", "lane", "mask", "other", "offset", "activeSize",
                                      "numActiveWarps", "shared", "thBlkId", "widx"};

// `text` (a template's pattern or a generated body) with those names spelled with `prefix`.
std::string with_prefix(const std::string& text, const std::string& prefix) {
  if (prefix.empty()) return text;
  std::string out = text;
  for (const char* n : k_helper_names)
    RE2::GlobalReplace(&out, RE2(std::string("\\b") + n + "\\b"), prefix + n);
  return out;
}

// The body as one line with single spaces (the code view has comments and strings blanked).
std::string flat_body(const std::string& code, const Function& f) {
  return normalise_space(code.substr(f.body.begin, f.body.size()));
}

// A template's pattern with its names spelled with `prefix`, compiled once per prefix.
const RE2& prefixed(const std::string& pattern, const std::string& prefix) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::string>, std::unique_ptr<RE2>> compiled;
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<RE2>& re = compiled[{pattern, prefix}];
  if (!re) re = std::make_unique<RE2>(with_prefix(pattern, prefix));
  return *re;
}

// GPU Coder's threadGroupReduction, all releases seen: a halving tree over the mask's lanes.
const RE2& thread_group_template(const std::string& prefix) {
  static const std::string re(
      R"(\{ (?:[A-Za-z_][\w ]*? (?:activeSize|offset|other); )*activeSize = __popc\(mask\); )"
      R"(offset = \(activeSize \+ 1U\) / 2U; while \(activeSize > 1U\) \{ )"
      R"((?:[A-Za-z_][\w ]*? other; )?other = (?:(\w+)\(val, offset, mask\)|__shfl_down_sync\(mask, val, offset\)); )"
      R"(if \(lane \+ offset < activeSize\) \{ (.+) \} activeSize = offset; )"
      R"(offset = \(offset \+ 1U\) / 2U; \} return val; \})");
  return prefixed(re, prefix);
}

// GPU Coder's workGroupReduction: per-warp trees, partials in __shared__, warp 0's second tree.
const RE2& work_group_template(const std::string& prefix) {
  static const std::string re(
      R"(\{ __shared__ [A-Za-z_][\w ]*? shared\[32\]; (?:[A-Za-z_][\w ]*? (?:lane|widx|thBlkId); )*)"
      R"(thBlkId = static_cast<[\w ]+>\(mwGetThreadIndexWithinBlock\(\)\); lane = thBlkId % warpSize; )"
      R"((?:widx = thBlkId / warpSize|thBlkId /= warpSize); val = (\w+)\(val, lane, mask\); )"
      R"(if \(lane == 0U\) \{ shared\[(?:widx|thBlkId)\] = val; \} __syncthreads\(\); )"
      R"(mask = __ballot_sync\(MAX_uint32_T, lane < numActiveWarps\); val = shared\[lane\]; )"
      R"(if \((?:widx|thBlkId) == 0U\) \{ val = (\w+)\(val, lane, mask\); \} return val; \})");
  return prefixed(re, prefix);
}

std::string thread_group_body(const std::string& type, const std::string& combine) {
  return "{\n"
         "  /* gc2cl: the warp's shuffle tree in five rounds over __local lanes (OpenCL C 1.2 has no\n"
         "     shuffles); every work-item runs every round, so that all reach each barrier. */\n"
         "  __local " + type + " *gc2cl_values = (__local " + type + " *)gc2cl_lanes;\n"
         "  const uint gc2cl_tid = (uint)mwGetThreadIndexWithinBlock();\n"
         "  const uint gc2cl_size = (uint)mwGetThreadsPerBlock();\n"
         "  uint activeSize = popcount((uint)mask);\n"
         "  uint offset = (activeSize + 1U) / 2U;\n"
         "  uint gc2cl_round;\n"
         "  " + type + " other;\n"
         "  for (gc2cl_round = 0U; gc2cl_round < 5U; gc2cl_round++) {\n"
         "    gc2cl_values[gc2cl_tid] = val;\n"
         "    barrier(CLK_LOCAL_MEM_FENCE);\n"
         "    if (activeSize > 1U) {\n"
         "      /* __shfl_down_sync: the value `offset` lanes up in the same warp, else its own */\n"
         "      other = (gc2cl_tid % 32U + offset < 32U && gc2cl_tid + offset < gc2cl_size)\n"
         "                  ? gc2cl_values[gc2cl_tid + offset] : val;\n"
         "      if (lane + offset < activeSize) {\n"
         "        " + combine + "\n"
         "      }\n"
         "      activeSize = offset;\n"
         "      offset = (offset + 1U) / 2U;\n"
         "    }\n"
         "    barrier(CLK_LOCAL_MEM_FENCE);\n"
         "  }\n"
         "  return val;\n"
         "}";
}

std::string work_group_body(const std::string& type, const std::string& tree) {
  return "{\n"
         "  /* gc2cl: the per-warp partials (CUDA: __shared__ " + type + " shared[32]) are the kernel's\n"
         "     __local gc2cl_partials; the second tree runs in every warp and warp 0's result is\n"
         "     kept, so that all work-items reach its barriers. */\n"
         "  __local " + type + " *shared = (__local " + type + " *)gc2cl_partials;\n"
         "  const uint thBlkId = (uint)mwGetThreadIndexWithinBlock();\n"
         "  const uint lane = thBlkId % 32U;\n"
         "  const uint widx = thBlkId / 32U;\n"
         "  " + type + " gc2cl_total;\n"
         "  val = " + tree + "(val, lane, mask, gc2cl_lanes);\n"
         "  if (lane == 0U) {\n"
         "    shared[widx] = val;\n"
         "  }\n"
         "  barrier(CLK_LOCAL_MEM_FENCE);\n"
         "  mask = gc2cl_ballot(MAX_uint32_T, lane < numActiveWarps, gc2cl_votes);\n"
         "  val = shared[lane];\n"
         "  gc2cl_total = " + tree + "(val, lane, mask, gc2cl_lanes);\n"
         "  if (widx == 0U) {\n"
         "    val = gc2cl_total;\n"
         "  }\n"
         "  return val;\n"
         "}";
}

// A `for` head every work-item runs alike: it names only its loop variable, type names and
// literals (for (int32_T o = 16; o > 0; o >>= 1)).
bool uniform_for(const std::string& head) {
  static const RE2 for_head(R"(^for\s*\((.*)\)\s*$)");
  std::string inside;
  if (!RE2::FullMatch(head, for_head, &inside)) return false;
  static const std::set<std::string> k_types = {
      "int", "unsigned", "long", "short", "char", "signed", "const", "uint", "int8_T", "uint8_T",
      "int16_T", "uint16_T", "int32_T", "uint32_T", "int64_T", "uint64_T"};
  std::string loop_var;
  for (std::size_t p = 0; p < inside.size();) {
    if (!is_ident_char(inside[p]) || std::isdigit(static_cast<unsigned char>(inside[p]))) {
      // skip a number with its suffix, or one character of punctuation
      if (std::isdigit(static_cast<unsigned char>(inside[p])))
        while (p < inside.size() && is_ident_char(inside[p])) ++p;
      else
        ++p;
      continue;
    }
    std::size_t e = p;
    while (e < inside.size() && is_ident_char(inside[e])) ++e;
    const std::string id = inside.substr(p, e - p);
    p = e;
    if (k_types.count(id) != 0) continue;
    if (loop_var.empty()) loop_var = id;
    if (id != loop_var) return false;
  }
  return !loop_var.empty();
}

// Why a call at `pos` may not be reached by every work-item of the group; "" when it is: in the
// kernel's top-level statements or loops of uniform_for, after no `return`, not the operand of
// ?:, && or ||, not the body of an if/loop without braces.
std::string not_uniform(const std::string& code, const Function& kernel, std::size_t pos) {
  std::vector<std::string> open_heads;  // the statement head before each enclosing '{'
  std::size_t statement = kernel.body.begin + 1;
  int parens = 0;
  for (std::size_t i = kernel.body.begin + 1; i < pos; ++i) {
    const char c = code[i];
    if (c == '(') ++parens;
    if (c == ')') --parens;
    if (parens != 0) continue;
    if (c == '{') open_heads.push_back(normalise_space(code.substr(statement, i - statement)));
    if (c == '}' && !open_heads.empty()) open_heads.pop_back();
    if (c == '{' || c == '}' || c == ';') statement = i + 1;
  }
  for (const std::string& head : open_heads)
    if (!uniform_for(head)) return "inside a block of control flow";
  if (!find_identifier(code, Span{kernel.body.begin, pos}, "return").empty())
    return "after a return";
  const std::string head = normalise_space(code.substr(statement, pos - statement));
  static const RE2 control(R"(^(if|else|for|while|do|switch|case|default)\b)");
  if (RE2::PartialMatch(head, control)) return "in the body of '" + head.substr(0, head.find(' ')) + "'";
  // ?:, && or || still open at the call (not inside a group closed before it) make it an operand
  // that may not be evaluated.
  std::vector<int> open_operators;  // paren depth of each pending operator
  int depth = 0;
  for (std::size_t i = 0; i < head.size(); ++i) {
    const char c = head[i];
    if (c == '(') ++depth;
    if (c == ')') {
      while (!open_operators.empty() && open_operators.back() >= depth) open_operators.pop_back();
      --depth;
    }
    const bool logical = i + 1 < head.size() && ((c == '&' && head[i + 1] == '&') ||
                                                 (c == '|' && head[i + 1] == '|'));
    if (c == '?' || logical) open_operators.push_back(depth);
    if (logical) ++i;
  }
  if (!open_operators.empty()) return "in a conditional expression";
  return "";
}

int lanes_for(const Function& kernel) {
  int n = 0;
  for (char c : kernel.launch_bounds) {
    if (c < '0' || c > '9') break;
    n = n * 10 + (c - '0');
    if (n > 1024) break;
  }
  return n > 0 && n <= 1024 ? n : 1024;
}

}  // namespace

WarpReductions::WarpReductions(const std::string& code_view, const Structure& structure,
                               const std::vector<int>& helper_defs)
    : m_code(code_view) {
  struct Seen {
    int function;
    std::string name;
    WarpHelper helper;
    std::string body;
    bool recognised;
    std::string shuffle;  // the shuffle helper a thread-group tree calls
    std::string tree;     // the thread-group tree a work-group reduction calls
  };
  std::vector<Seen> seen;
  for (int fi : helper_defs) {
    const Function& f = structure.functions[static_cast<std::size_t>(fi)];
    const std::string body = flat_body(m_code, f);
    Seen s{fi, f.name, {}, "", false, "", ""};
    std::string shuffle, combine, tree1, tree2, prefix;
    if (names_are(f, {"val", "lane", "mask"}, &prefix) && fits_a_lane(f.return_type) &&
        RE2::FullMatch(body, thread_group_template(prefix), &shuffle, &combine)) {
      s.recognised = true;
      s.shuffle = shuffle;
      s.helper.kind = WarpHelperKind::ThreadGroup;
      s.helper.extra_params = ", __local ulong *gc2cl_lanes";
      s.helper.call_args = ", gc2cl_lanes";
      // The generated body spells its names as the chart does; the combine is the chart's own
      // text already, so it goes in after the renaming.
      s.body = with_prefix(thread_group_body(f.return_type, "\x01"), prefix);
      s.body.replace(s.body.find('\x01'), 1, combine);
    } else if (names_are(f, {"val", "mask", "numActiveWarps"}, &prefix) && fits_a_lane(f.return_type) &&
               RE2::FullMatch(body, work_group_template(prefix), &tree1, &tree2) && tree1 == tree2) {
      s.recognised = true;
      s.tree = tree1;
      s.helper.kind = WarpHelperKind::WorkGroup;
      s.helper.extra_params =
          ", __local ulong *gc2cl_partials, __local ulong *gc2cl_lanes, __local uint *gc2cl_votes";
      s.helper.call_args = ", gc2cl_partials, gc2cl_lanes, gc2cl_votes";
      s.body = with_prefix(work_group_body(f.return_type, tree1), prefix);
    } else if (f.params.size() == 3 && calls_function(m_code, f.body, "__shfl_down_sync") &&
               body.find("__shfl_up") == std::string::npos &&
               body.find("__shfl_xor") == std::string::npos &&
               body.find("__shfl_sync") == std::string::npos) {
      // Recognised only as what a recognised tree calls (checked below).
      s.recognised = true;
      s.helper.kind = WarpHelperKind::Shuffle;
    }
    seen.push_back(s);
  }
  // A name is rewritten only when all its definitions are one kind, each piece it relies on is
  // recognised too, and a shuffle helper serves only recognised trees.
  auto kind_of = [&](const std::string& name, WarpHelperKind* kind) {
    bool any = false;
    for (const Seen& s : seen) {
      if (s.name != name) continue;
      if (!s.recognised || (any && s.helper.kind != *kind)) return false;
      *kind = s.helper.kind;
      any = true;
    }
    return any;
  };
  std::set<std::string> trees, shuffles;
  for (const Seen& s : seen) {
    WarpHelperKind k{};
    if (s.helper.kind != WarpHelperKind::ThreadGroup || !kind_of(s.name, &k)) continue;
    if (!s.shuffle.empty() && !(kind_of(s.shuffle, &k) && k == WarpHelperKind::Shuffle)) continue;
    trees.insert(s.name);
    if (!s.shuffle.empty()) shuffles.insert(s.shuffle);
  }
  for (const Seen& s : seen) {
    WarpHelperKind k{};
    if (!kind_of(s.name, &k)) continue;
    const bool ok = (k == WarpHelperKind::ThreadGroup && trees.count(s.name) != 0) ||
                    (k == WarpHelperKind::WorkGroup && trees.count(s.tree) != 0) ||
                    (k == WarpHelperKind::Shuffle && shuffles.count(s.name) != 0);
    if (!ok) continue;
    m_bodies[s.function] = s.body;  // overloads differ in type and combine
    m_helpers[s.name] = s.helper;
  }
}

std::string WarpReductions::body(int function_index) const {
  auto it = m_bodies.find(function_index);
  return it == m_bodies.end() ? "" : it->second;
}

const WarpHelper* WarpReductions::helper(const std::string& name) const {
  auto it = m_helpers.find(name);
  return it == m_helpers.end() ? nullptr : &it->second;
}

WarpKernelRewrite WarpReductions::rewrite_kernel(const Function& kernel) const {
  WarpKernelRewrite out;
  bool lanes = false, partials = false, votes = false;
  auto place = [&](std::size_t name_pos, std::size_t name_len, const std::string& what,
                   const std::string& rename, const std::string& args) {
    const std::size_t open = skip_space(m_code, name_pos + name_len);
    if (open >= kernel.body.end || m_code[open] != '(') return false;
    const std::size_t close = matching_bracket(m_code, open, kernel.body.end);
    if (close == std::string::npos) return false;
    const std::string why = not_uniform(m_code, kernel, name_pos);
    if (!why.empty() && out.unsupported.empty())
      out.unsupported = what + " is called " + why +
                        "; gc2cl translates warp primitives only where every work-item of the "
                        "group reaches them (their barriers, and CUDA's result, assume it)";
    if (!rename.empty()) out.edits.push_back({Span{name_pos, name_pos + name_len}, rename});
    if (!args.empty()) out.edits.push_back({Span{close, close}, args});
    return true;
  };
  for (const auto& [name, h] : m_helpers) {
    for (std::size_t hit : find_identifier(m_code, kernel.body, name)) {
      if (h.kind == WarpHelperKind::Shuffle) {
        if (out.unsupported.empty())
          out.unsupported = "calls the warp shuffle helper '" + name + "' outside GPU Coder's reduction";
        continue;
      }
      if (!place(hit, name.size(), "GPU Coder's warp reduction '" + name + "'", "", h.call_args))
        continue;
      lanes = true;
      if (h.kind == WarpHelperKind::WorkGroup) partials = votes = true;
    }
  }
  for (std::size_t hit : find_identifier(m_code, kernel.body, "__ballot_sync"))
    if (place(hit, 13, "__ballot_sync", "gc2cl_ballot", ", gc2cl_votes")) votes = true;
  // The other warp primitives, called directly by a kernel (gc2cl_device.h's "warp votes").
  struct Primitive {
    const char* cuda;
    const char* cl;
    bool shuffle;  // takes gc2cl_lanes (and a width, 32 when left out)
  };
  static const Primitive k_primitives[] = {
      {"__shfl_sync", "gc2cl_shfl", true},         {"__shfl_up_sync", "gc2cl_shfl_up", true},
      {"__shfl_down_sync", "gc2cl_shfl_down", true}, {"__shfl_xor_sync", "gc2cl_shfl_xor", true},
      {"__any_sync", "gc2cl_any", false},          {"__all_sync", "gc2cl_all", false},
      {"__activemask", "gc2cl_activemask", false}};
  for (const Primitive& p : k_primitives) {
    const std::string cuda = p.cuda;
    for (std::size_t hit : find_identifier(m_code, kernel.body, cuda)) {
      const std::size_t open = skip_space(m_code, hit + cuda.size());
      if (open >= kernel.body.end || m_code[open] != '(') continue;
      const std::size_t close = matching_bracket(m_code, open, kernel.body.end);
      if (close == std::string::npos) continue;
      const std::size_t count = split_top_level(m_code, Span{open + 1, close}).size();
      std::string args;
      if (p.shuffle) {
        if (count != 3 && count != 4) continue;  // not CUDA's form: left to warp/shuffle
        args = std::string(count == 3 ? ", 32" : "") + ", gc2cl_lanes";
        lanes = true;
      } else if (cuda != "__activemask") {
        if (count != 2) continue;
        args = ", gc2cl_votes";
        votes = true;
      }
      place(hit, cuda.size(), cuda, p.cl, args);
    }
  }
  // __syncwarp: the whole group's barrier (stronger than the warp's; every work-item reaches it).
  for (std::size_t hit : find_identifier(m_code, kernel.body, "__syncwarp")) {
    const std::size_t open = skip_space(m_code, hit + 10);
    if (open >= kernel.body.end || m_code[open] != '(') continue;
    const std::size_t close = matching_bracket(m_code, open, kernel.body.end);
    if (close == std::string::npos) continue;
    const std::string why = not_uniform(m_code, kernel, hit);
    if (!why.empty() && out.unsupported.empty())
      out.unsupported = "__syncwarp is called " + why +
                        ", but the barrier it becomes must be reached by every work-item of the group";
    out.edits.push_back({Span{hit, close + 1}, "barrier(CLK_LOCAL_MEM_FENCE)"});
  }
  std::sort(out.edits.begin(), out.edits.end(),
            [](const WarpKernelRewrite::Edit& a, const WarpKernelRewrite::Edit& b) {
              return a.span.begin < b.span.begin;
            });
  const std::string n = std::to_string(lanes_for(kernel));
  if (lanes) out.hoisted += "\n  __local ulong gc2cl_lanes[" + n + "];";
  if (partials) out.hoisted += "\n  __local ulong gc2cl_partials[32];";
  if (votes) out.hoisted += "\n  __local uint gc2cl_votes[" + n + "];";
  return out;
}

}  // namespace gc2cl
