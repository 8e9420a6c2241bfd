#include "translate/launch_call.h"

#include <algorithm>

namespace gc2cl {

namespace {

constexpr std::size_t k_width = 100;

// Greedy fill to k_width columns: the line index of every chunk.
std::vector<int> fill_lines(const std::vector<std::string>& chunks, const std::string& indent,
                            std::size_t first_col) {
  std::vector<int> line_of;
  std::size_t col = first_col;
  int line = 0;
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    if (i > 0 && col + 1 + chunks[i].size() > k_width) {
      ++line;
      col = indent.size() + chunks[i].size();
    } else {
      col += (i > 0 ? 1 : 0) + chunks[i].size();
    }
    line_of.push_back(line);
  }
  return line_of;
}

}  // namespace

std::string layout_chunks(const std::vector<std::string>& chunks, const std::string& indent,
                          int lines, std::size_t first_col) {
  if (chunks.empty()) return std::string(static_cast<std::size_t>(std::max(0, lines - 1)), '\n');
  const int n = static_cast<int>(chunks.size());
  lines = std::max(1, lines);
  std::vector<int> line_of = fill_lines(chunks, indent, first_col);
  const int filled = line_of.back() + 1;
  if (filled < lines) {
    // Keep the statement's line count: spread the chunks over exactly `lines` lines.
    for (int i = 0; i < n; ++i) line_of[static_cast<std::size_t>(i)] = std::min(i * lines / n, lines - 1);
    if (n < lines) {
      for (int i = 0; i < n; ++i) line_of[static_cast<std::size_t>(i)] = i;
      if (n > 1) line_of[static_cast<std::size_t>(n - 1)] = lines - 1;
    }
  }
  std::string out;
  int current = 0;
  for (int i = 0; i < n; ++i) {
    const int target = line_of[static_cast<std::size_t>(i)];
    if (i == 0) {
      out += chunks[0];
      continue;
    }
    if (target == current) {
      out += " " + chunks[static_cast<std::size_t>(i)];
      continue;
    }
    while (current < target) {
      out += "\n";
      ++current;
    }
    out += indent + chunks[static_cast<std::size_t>(i)];
  }
  while (current < lines - 1) {  // a single chunk standing for several lines
    out += "\n";
    ++current;
  }
  return out;
}

std::string launch_call_text(const KernelPlan& plan, const Launch& launch, const std::string& indent,
                             int lines, std::size_t first_col) {
  std::vector<std::string> chunks;
  const std::string& grid = launch.config.size() > 0 ? launch.config[0] : std::string("1U");
  const std::string& block = launch.config.size() > 1 ? launch.config[1] : std::string("1U");
  if (plan.packed) {
    chunks.push_back("{ " + plan.layout.struct_name + " gc2cl_args_v{};");
    for (std::size_t i = 0; i < plan.packed_names.size(); ++i)
      chunks.push_back("gc2cl_args_v." + plan.packed_names[i] + " = static_cast<" +
                       plan.packed_host_types[i] + ">(" +
                       launch.args[static_cast<std::size_t>(plan.packed_launch_args[i])] + ");");
  }
  chunks.push_back("gc2cl::launch(gc2cl_program, \"" + plan.cl_name + "\", " + grid + ", " + block +
                   ",");
  std::vector<std::string> args;
  for (const BoundaryParam& b : plan.params) {
    const std::string arg =
        b.launch_arg >= 0 ? launch.args[static_cast<std::size_t>(b.launch_arg)] : std::string();
    switch (b.role) {
      case ParamRole::Buffer:
        args.push_back("gc2cl::global_arg(" + arg + ")");
        break;
      case ParamRole::Scalar:
      case ParamRole::StructByValue:
        args.push_back("gc2cl::scalar_arg<" + b.host_type + ">(" + arg + ")");
        break;
      case ParamRole::EmxData:
        args.push_back("gc2cl::global_arg((" + arg + ").data)");
        break;
      case ParamRole::ResidentEmxData:
        args.push_back("gc2cl::global_arg(gc2cl::resident_emx_data(" + arg + "))");
        break;
      case ParamRole::ResidentEmxSize:
        args.push_back("gc2cl::global_arg(gc2cl::resident_emx_size(" + arg + "))");
        break;
      case ParamRole::CoderArrayData:
        args.push_back("gc2cl::global_arg((" + arg + ").data())");
        break;
      case ParamRole::CoderArraySize:
        args.push_back("gc2cl::scalar_arg<int>((" + arg + ").size(" + std::to_string(b.dimension) + "))");
        break;
      case ParamRole::PackedSlot:
        args.push_back("gc2cl::packed_arg(&gc2cl_args_v, sizeof gc2cl_args_v)");
        break;
      case ParamRole::ConstantTable:
        args.push_back("gc2cl::global_arg(gc2cl::symbol_address(\"" + b.name + "\", " +
                       b.symbol_bytes + "))");
        break;
    }
  }
  const std::string close = plan.packed ? "}); }" : "});";
  if (args.empty()) {
    chunks.back() += " {" + close;
  } else {
    for (std::size_t i = 0; i < args.size(); ++i) {
      std::string c = (i == 0 ? "{" : "") + args[i];
      c += i + 1 < args.size() ? "," : close;
      chunks.push_back(c);
    }
  }
  return layout_chunks(chunks, indent, lines, first_col);
}

std::string unsupported_launch_text(const Launch& launch, const std::string& cl_name,
                                    const std::string& indent, int lines, std::size_t first_col) {
  const std::string& grid = launch.config.size() > 0 ? launch.config[0] : std::string("1U");
  const std::string& block = launch.config.size() > 1 ? launch.config[1] : std::string("1U");
  std::vector<std::string> chunks{
      "/* gc2cl: kernel " + cl_name + " is not translated (see the report) */",
      "gc2cl::launch(gc2cl_program, \"" + cl_name + "\", " + grid + ", " + block + ", {});"};
  return layout_chunks(chunks, indent, lines, first_col);
}

}  // namespace gc2cl
