#include "verify/harness.h"

#include <algorithm>

namespace gc2cl {

namespace {
using Role = EntryParam::Role;

std::string var(std::size_t i) { return "p" + std::to_string(i); }

int lanes(const EntryParam& p) {
  const std::string& t = p.data_type.empty() ? p.c_type : p.data_type;
  return t.rfind("creal", 0) == 0 ? 2 : 1;
}

bool is_emx(const EntryParam& p) {
  return p.role == Role::EmxIn || p.role == Role::EmxOut || p.role == Role::EmxInOut;
}

// prod(sizes) of `count` int32 sizes at `sizes`, negative extents counting as 0.
std::string elements(const std::string& sizes, std::size_t count) {
  std::string n = "1LL";
  for (std::size_t k = 0; k < count; ++k) {
    const std::string v = sizes + "[" + std::to_string(k) + "]";
    n += " * (" + v + " < 0 ? 0LL : static_cast<long long>(" + v + "))";
  }
  return "(" + n + ")";
}

// The parameter's storage as a flat array of its records.
std::string record(const EntryParam& p, std::size_t i) {
  return "reinterpret_cast<" + p.c_type + "*>(&" + var(i) + ")";
}

// A *_data output's element count: prod(size), clamped to [0, capacity].
std::string clamped_count(const EntryPoint& entry, const EntryParam& p) {
  const EntryParam& z = entry.params[static_cast<std::size_t>(p.size_param)];
  const std::string size = var(static_cast<std::size_t>(p.size_param));
  std::string n = "1LL";
  for (std::uint64_t k = 0; k < z.count; ++k) {
    const std::string v = size + "[" + std::to_string(k) + "]";
    n += " * (" + v + " < 0 ? 0LL : static_cast<long long>(" + v + "))";
  }
  const std::string cap = std::to_string(p.count / static_cast<std::uint64_t>(lanes(p)));
  return "static_cast<std::uint64_t>((" + n + ") < " + cap + "LL ? (" + n + ") : " + cap + "LL)";
}
}  // namespace

std::vector<HarnessOutput> harness_outputs(const EntryPoint& entry) {
  std::vector<HarnessOutput> out;
  if (entry.return_type != "void") out.push_back({"return", entry.return_elem, -1});
  for (std::size_t i = 0; i < entry.params.size(); ++i) {
    const EntryParam& p = entry.params[i];
    if (!p.cell_type.empty()) {  // a cell array: its size, every cell's sizes, every cell's elements
      out.push_back({p.name + ".size", ElemType::I32, static_cast<int>(i)});
      out.push_back({p.name + "{}.size", ElemType::I32, static_cast<int>(i)});
      out.push_back({p.name + "{}", p.elem, static_cast<int>(i)});
      continue;
    }
    if (p.role == Role::EmxOut || p.role == Role::EmxInOut) {
      out.push_back({p.name + ".size", ElemType::I32, static_cast<int>(i)});
      out.push_back({p.name, p.elem, static_cast<int>(i)});
      continue;
    }
    if (p.role != Role::InOut && p.role != Role::DataOut && p.role != Role::SizeOut) continue;
    if (p.fields.empty()) out.push_back({p.name, p.elem, static_cast<int>(i)});
    for (const auto& f : p.fields) out.push_back({p.name + f.path, f.elem, static_cast<int>(i)});
  }
  return out;
}

std::string make_harness(const EntryPoint& entry, const std::string& project, bool call_initialize) {
  std::string s;
  s += "// gc2cl verify harness for '" + entry.name + "' (generated; compiled against the reference\n"
       "// and against the translation alike).\n"
       "#include <cfenv>\n#include <chrono>\n#include <cstdint>\n#include <cstdio>\n#include <cstdlib>\n#include <cstring>\n"
       "#include <string>\n\n";
  if (entry.header.empty()) {
    s += "#include \"rtwtypes.h\"\n";
    for (const std::string& h : entry.type_headers) s += "#include \"" + h + "\"\n";
    s += "\n" + entry.prototype + "\n\n";
  } else {
    s += "#include \"" + entry.header + "\"\n";
  }
  // The CUDA API: the reference's is cuda_reference.h (always included), the translation's the
  // runtime's opencl_helper.h.
  s += "#ifndef GC2CL_CUDA_REFERENCE_H\n#include \"opencl_helper.h\"\n#endif\n";
  if (!project.empty()) {
    if (call_initialize) s += "#include \"" + project + "_initialize.h\"\n";
    s += "#include \"" + project + "_terminate.h\"\n";
  }
  s += "\nstatic std::FILE* in_file;\nstatic std::FILE* out_file;\n"
       "static void take(void* p, std::size_t bytes) {\n"
       "  if (std::fread(p, 1, bytes, in_file) != bytes) {\n"
       "    std::fprintf(stderr, \"verify harness: input file too short\\n\");\n"
       "    std::exit(65);\n  }\n}\n"
       "static void give(const void* p, std::uint64_t count, std::size_t elem) {\n"
       "  std::fwrite(&count, sizeof count, 1, out_file);\n"
       "  if (count != 0) std::fwrite(p, elem, count, out_file);\n}\n"
       "static std::uint64_t cell_elements(const int32_T* size, int32_T dims) {\n"
       "  std::uint64_t n = 1;\n"
       "  for (int32_T k = 0; k < dims; ++k) n *= size[k] < 0 ? 0 : static_cast<std::uint64_t>(size[k]);\n"
       "  return n;\n}\n\n";
  // Parameters live in static storage: data buffers may be large.
  for (std::size_t i = 0; i < entry.params.size(); ++i) {
    const EntryParam& p = entry.params[i];
    if (is_emx(p) && p.coder_array) {
      s += "static coder::array<" + p.data_type + ", " + std::to_string(p.dims.size()) + "> " + var(i) +
           ";\nstatic int32_T " + var(i) + "_size[" + std::to_string(p.dims.size()) + "];\n";
    } else if (is_emx(p)) {
      s += "static " + p.c_type + " " + var(i) + ";\nstatic int32_T " + var(i) + "_size[" +
           std::to_string(p.dims.size()) + "];\n";
    } else if (p.role == Role::DataOut || p.role == Role::VarIn) {
      s += "static " + p.c_type + " " + var(i) + "[" + std::to_string(p.count / lanes(p)) + "];\n";
    } else if (!p.extent.empty()) {
      s += "static " + p.c_type + " " + var(i) + "[" + p.extent + "];\n";
    } else if (!p.global_name.empty()) {
      s += "static " + p.c_type + "& " + var(i) + " = " + p.global_name + ";\n";
    } else {
      s += "static " + p.c_type + " " + var(i) + ";\n";
    }
  }
  for (std::size_t i = 0; i < entry.params.size(); ++i) {
    if (entry.params[i].on_device) s += "static " + entry.params[i].c_type + "* " + var(i) + "_dev;\n";
  }
  s += "\nint main(int argc, char** argv) {\n"
       "  if (argc != 3) return 64;\n"
       "  in_file = std::fopen(argv[1], \"rb\");\n"
       "  out_file = std::fopen(argv[2], \"wb\");\n"
       "  if (!in_file || !out_file) return 66;\n"
       "  // verify's accuracy mode runs the reference again rounding upward and downward.\n"
       "  if (const char* mode = std::getenv(\"GC2CL_REF_ROUNDING\")) {\n"
       "    if (std::strcmp(mode, \"upward\") == 0) std::fesetround(FE_UPWARD);\n"
       "    if (std::strcmp(mode, \"downward\") == 0) std::fesetround(FE_DOWNWARD);\n"
       "  }\n";
  // A Simulink model initializes its states and ports before its inputs are set.
  if (entry.model_step) s += "  " + entry.name + "_initialize();\n";
  for (std::size_t i = 0; i < entry.params.size(); ++i) {
    const EntryParam& p = entry.params[i];
    if (p.role == Role::DataOut || p.role == Role::SizeOut || p.role == Role::Workspace ||
        p.role == Role::SizeIn) {
      continue;
    }
    const std::string dims = std::to_string(p.dims.size());
    if (p.role == Role::VarIn) {
      // Its sizes, then as many elements as they give (at most the capacity).
      const std::string size = var(static_cast<std::size_t>(p.size_param));
      s += "  {\n    take(" + size + ", sizeof " + size + ");\n";
      s += "    const long long n = " + elements(size, p.dims.size()) + ";\n";
      s += "    if (n > " + std::to_string(p.count / lanes(p)) +
           "LL) { std::fprintf(stderr, \"verify harness: " + p.name + " larger than its capacity\\n\"); return 65; }\n";
      s += "    take(" + var(i) + ", static_cast<std::size_t>(n) * sizeof " + var(i) + "[0]);\n  }\n";
      continue;
    }
    if (is_emx(p) && p.coder_array) {
      // A coder::array: an input sized from the file (set_size) and filled through data(); an
      // output left empty for the entry point to size.
      const std::string v = var(i);
      if (p.role != Role::EmxOut) {
        s += "  {\n    take(" + v + "_size, sizeof " + v + "_size);\n    " + v + ".set_size(";
        for (std::size_t k = 0; k < p.dims.size(); ++k)
          s += (k ? ", " : "") + std::string(v + "_size[" + std::to_string(k) + "] < 0 ? 0 : ") + v + "_size[" +
               std::to_string(k) + "]";
        s += ");\n    take(" + v + ".data(), static_cast<std::size_t>(" + v + ".numel()) * sizeof(" +
             p.data_type + "));\n  }\n";
      }
      continue;
    }
    if (is_emx(p)) {
      // An emxArray the harness owns: an input with its sizes and elements from the file, an
      // output empty, for the entry point to size (emxEnsureCapacity) and fill.
      const std::string v = var(i);
      s += "  {\n    " + v + ".size = " + v + "_size;\n    " + v + ".numDimensions = " + dims + ";\n";
      if (p.role != Role::EmxOut) {
        s += "    take(" + v + "_size, sizeof " + v + "_size);\n";
        s += "    const long long n = " + elements(v + "_size", p.dims.size()) + ";\n";
        s += "    " + v + ".data = static_cast<" + p.data_type + "*>(std::calloc(n > 0 ? n : 1, sizeof(" +
             p.data_type + ")));\n";
        s += "    if (" + v + ".data == nullptr) return 71;\n";
        s += "    take(" + v + ".data, static_cast<std::size_t>(n) * sizeof(" + p.data_type + "));\n";
        s += "    " + v + ".allocatedSize = static_cast<int32_T>(n);\n";
      } else {
        s += "    " + v + ".data = nullptr;\n    " + v + ".allocatedSize = 0;\n";
      }
      s += "    " + v + ".canFreeData = " + (p.role == Role::EmxOut ? "true" : "false") + ";\n  }\n";
      continue;
    }
    if (p.fields.empty()) {
      s += "  take(&" + var(i) + ", sizeof " + var(i) + ");\n";
      continue;
    }
    // Records field by field, so the file does not depend on the struct's padding.
    s += "  for (std::uint64_t k = 0; k < " + std::to_string(p.count) + "; ++k) {\n";
    for (const auto& f : p.fields) {
      s += "    take(&" + record(p, i) + "[k]" + f.path + ", sizeof(" + record(p, i) + "[k]" + f.path + "));\n";
    }
    s += "  }\n";
  }
  if (call_initialize) s += "  " + project + "_initialize();\n";
  for (std::size_t i = 0; i < entry.params.size(); ++i) {
    if (!entry.params[i].on_device) continue;
    const std::string v = var(i);
    s += "  if (cudaMalloc(reinterpret_cast<void**>(&" + v + "_dev), sizeof " + v + ") != cudaSuccess ||\n"
         "      cudaMemcpy(" + v + "_dev, " + v + ", sizeof " + v + ", cudaMemcpyHostToDevice) != cudaSuccess) return 71;\n";
  }
  // The call's wall time, for the report: OUT.time, in nanoseconds.
  // The OpenCL context is set up before the timed call (programs still load at first launch).
  s += "  (void)cudaDeviceSynchronize();\n";
  s += "  const auto call_start = std::chrono::steady_clock::now();\n  ";
  if (entry.model_step) {
    s += entry.name + "_step();\n";
  } else {
    if (entry.return_type != "void") s += "const " + entry.return_type + " result = ";
    s += entry.name + "(";
    for (std::size_t i = 0; i < entry.params.size(); ++i) {
      const EntryParam& p = entry.params[i];
      if (i) s += ", ";
      s += p.on_device ? var(i) + "_dev" : (p.pointer_depth == 1 ? "&" : "") + var(i);
    }
    s += ");\n";
  }
  s += "  {\n    const long long ns = std::chrono::duration_cast<std::chrono::nanoseconds>(\n"
       "        std::chrono::steady_clock::now() - call_start).count();\n"
       "    if (std::FILE* t = std::fopen((std::string(argv[2]) + \".time\").c_str(), \"w\")) {\n"
       "      std::fprintf(t, \"%lld\\n\", ns);\n      std::fclose(t);\n    }\n  }\n";
  for (std::size_t i = 0; i < entry.params.size(); ++i) {
    const EntryParam& p = entry.params[i];
    if (!p.on_device || p.role != Role::InOut) continue;
    s += "  if (cudaMemcpy(" + var(i) + ", " + var(i) + "_dev, sizeof " + var(i) +
         ", cudaMemcpyDeviceToHost) != cudaSuccess) return 71;\n";
  }
  if (entry.return_type != "void") {
    const int n = entry.return_type.rfind("creal", 0) == 0 ? 2 : 1;
    s += "  give(&result, " + std::to_string(n) + ", " +
         std::to_string(elem_info(entry.return_elem).bytes) + ");\n";
  }
  for (std::size_t i = 0; i < entry.params.size(); ++i) {
    const EntryParam& p = entry.params[i];
    const std::string elem = std::to_string(elem_info(p.elem).bytes);
    if (!p.cell_type.empty()) {
      // Cells in order; a cell the code left without an array counts as empty.
      const std::string v = var(i);
      const std::string cells = "static_cast<std::uint64_t>(" + elements(v + "_size", p.dims.size()) + ")";
      s += "  give(" + v + "_size, " + std::to_string(p.dims.size()) + ", 4);\n  {\n";
      s += "    std::uint64_t n = 0;\n";
      s += "    for (std::uint64_t k = 0; k < " + cells + "; ++k) n += " + v + ".data[k].f1 ? " + v +
           ".data[k].f1->numDimensions : 0;\n";
      s += "    std::fwrite(&n, sizeof n, 1, out_file);\n";
      s += "    for (std::uint64_t k = 0; k < " + cells + "; ++k) if (" + v + ".data[k].f1) std::fwrite(" + v +
           ".data[k].f1->size, 4, " + v + ".data[k].f1->numDimensions, out_file);\n";
      s += "    n = 0;\n";
      s += "    for (std::uint64_t k = 0; k < " + cells + "; ++k) if (" + v + ".data[k].f1) n += cell_elements(" + v +
           ".data[k].f1->size, " + v + ".data[k].f1->numDimensions);\n";
      s += "    n *= " + std::to_string(lanes(p)) + ";\n    std::fwrite(&n, sizeof n, 1, out_file);\n";
      s += "    for (std::uint64_t k = 0; k < " + cells + "; ++k) if (" + v + ".data[k].f1) std::fwrite(" + v +
           ".data[k].f1->data, " + elem + ", cell_elements(" + v + ".data[k].f1->size, " + v +
           ".data[k].f1->numDimensions) * " + std::to_string(lanes(p)) + ", out_file);\n  }\n";
    } else if ((p.role == Role::EmxOut || p.role == Role::EmxInOut) && p.coder_array) {
      const std::string v = var(i);
      for (std::size_t k = 0; k < p.dims.size(); ++k)
        s += "  " + v + "_size[" + std::to_string(k) + "] = " + v + ".size(" + std::to_string(k) + ");\n";
      s += "  give(" + v + "_size, " + std::to_string(p.dims.size()) + ", 4);\n";
      s += "  give(" + v + ".data(), static_cast<std::uint64_t>(" + v + ".numel()) * " +
           std::to_string(lanes(p)) + ", " + elem + ");\n";
    } else if (p.role == Role::EmxOut || p.role == Role::EmxInOut) {
      const std::string v = var(i);
      s += "  give(" + v + "_size, " + std::to_string(p.dims.size()) + ", 4);\n";
      s += "  give(" + v + ".data, static_cast<std::uint64_t>(" + elements(v + "_size", p.dims.size()) +
           ") * " + std::to_string(lanes(p)) + ", " + elem + ");\n";
    } else if (!p.fields.empty() && (p.role == Role::InOut || p.role == Role::DataOut)) {
      std::string n = std::to_string(p.count);
      if (p.role == Role::DataOut) n = clamped_count(entry, p);
      // Each leaf over every record: its element count, then each record's elements of it.
      for (const auto& f : p.fields) {
        s += "  {\n    const std::uint64_t n = " + n + ";\n";
        s += "    const std::uint64_t elements = n * " + std::to_string(f.count) + "ULL;\n";
        s += "    std::fwrite(&elements, sizeof elements, 1, out_file);\n";
        s += "    for (std::uint64_t k = 0; k < n; ++k) std::fwrite(&" + record(p, i) + "[k]" + f.path +
             ", sizeof(" + record(p, i) + "[k]" + f.path + "), 1, out_file);\n  }\n";
      }
    } else if (p.role == Role::InOut || p.role == Role::SizeOut) {
      s += "  give(&" + var(i) + ", " + std::to_string(p.count) + ", " + elem + ");\n";
    } else if (p.role == Role::DataOut) {
      const EntryParam& z = entry.params[static_cast<std::size_t>(p.size_param)];
      const std::string size = var(static_cast<std::size_t>(p.size_param));
      s += "  {\n    long long n = 1;\n";
      s += "    for (int k = 0; k < " + std::to_string(z.count) + "; ++k) n *= " + size +
           "[k] < 0 ? 0 : " + size + "[k];\n";
      s += "    const long long cap = " + std::to_string(p.count / lanes(p)) + ";\n";
      s += "    give(" + var(i) + ", static_cast<std::uint64_t>(n < cap ? n : cap) * " +
           std::to_string(lanes(p)) + ", " + elem + ");\n  }\n";
    }
  }
  if (!project.empty()) s += "  " + project + "_terminate();\n";
  if (entry.model_step) s += "  " + entry.name + "_terminate();\n";
  s += "  return std::fclose(out_file) == 0 ? 0 : 74;\n}\n";
  return s;
}

}  // namespace gc2cl
