#include "translate/coder_array_edits.h"

#include "translate/code_search.h"

namespace gc2cl {
namespace split_detail {

std::string coder_array_edits(const std::string& code, Span body, const CoderArrayParam& a,
                              std::vector<TextEdit>* edits) {
  auto ident_end = [&](std::size_t p) {
    while (p < code.size() && is_ident_char(code[p])) ++p;
    return p;
  };
  for (std::size_t hit : find_identifier(code, body, a.name)) {
    const std::size_t p = skip_space(code, hit + a.name.size());
    if (p < code.size() && code[p] == '[') {
      edits->push_back(TextEdit{Span{hit, hit + a.name.size()}, a.name + "_data", "generator/coder-array"});
      continue;
    }
    std::string member;
    std::size_t open = std::string::npos;
    if (p < code.size() && code[p] == '.') {
      const std::size_t m = skip_space(code, p + 1);
      member = code.substr(m, ident_end(m) - m);
      open = skip_space(code, ident_end(m));
    }
    const std::size_t close = open < code.size() && code[open] == '(' ? matching_bracket(code, open, body.end)
                                                                      : std::string::npos;
    if (close == std::string::npos) {
      return "coder::gpu_array '" + a.name + "' is used other than through " + a.name + "[i], .size(k), " +
             ".data() and .numel()";
    }
    const std::string inner = normalise_space(code.substr(open + 1, close - open - 1));
    std::string text;
    if (member == "data" && inner.empty()) {
      text = a.name + "_data";
    } else if (member == "numel" && inner.empty()) {
      for (int k = 0; k < a.rank; ++k) text += (k ? " * " : "(") + a.name + "_size" + std::to_string(k);
      text += ")";
    } else if (member == "size") {
      std::string digits = inner;
      while (!digits.empty() && (digits.back() == 'U' || digits.back() == 'u' || digits.back() == 'L')) digits.pop_back();
      const bool literal = !digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos;
      if (!literal || std::stoi(digits) >= a.rank)
        return "coder::gpu_array '" + a.name + "' is sized by a dimension that is not a literal below " +
               std::to_string(a.rank) + " (" + a.name + ".size(" + inner + "))";
      text = a.name + "_size" + digits;
    } else {
      return "coder::gpu_array '" + a.name + "' calls ." + member + "(), which device code cannot have";
    }
    edits->push_back(TextEdit{Span{hit, close + 1}, text, "generator/coder-array"});
  }
  return "";
}

}  // namespace split_detail
}  // namespace gc2cl
