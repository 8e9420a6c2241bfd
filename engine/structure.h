// Structure: what a token-level scan (no AST) finds in one CUDA/C++ translation unit: functions
// with their qualifiers and parameters, device globals, type blocks, includes and every kernel
// launch `NAME<<<cfg>>>(args);`, wherever its line breaks fall. Only code bytes are scanned.
#pragma once
#include <string>
#include <vector>

#include "diagnostic.h"
#include "source_text.h"
#include "span.h"

namespace gc2cl {

struct Param {
  Span span;                  // the parameter's text, trimmed
  std::string type;           // base type, whitespace-normalised, without const, '*', name, extent
                              // (e.g. "real_T", "unsigned int", "emxArray_real32_T")
  std::string name;           // "" for an unnamed prototype parameter
  bool is_const = false;      // `const` anywhere before the name (const T *p, const T x[N], const T n)
  int pointer_depth = 0;      // number of '*'
  bool is_array = false;      // declared as name[extent] or name[]
  std::string array_extent;   // "1000000" for x[1000000]; "" for x[] or a non-array; a
                              // multi-dimensional x[2][3] gives "2][3" (first '[' .. last ']')
  bool is_reference = false;  // T &x (C++ only; reported in kernels)
};

enum class FunctionKind { Host, Global, Device, HostDevice };

struct Function {
  FunctionKind kind = FunctionKind::Host;
  bool is_static = false;
  bool is_inline = false;      // inline or __inline__ or __forceinline__
  bool is_definition = false;  // has a body (otherwise a prototype ending in ';')
  bool is_extern_c = false;    // inside extern "C" { } or declared extern "C"
  std::string name;
  std::string return_type;     // whitespace-normalised, qualifiers removed ("void", "real_T")
  std::string launch_bounds;   // text inside __launch_bounds__(...), "" if absent
  std::vector<Param> params;   // empty for (void) or ()
  Span decl;                   // first qualifier .. ';' of a prototype or '}' of a definition
                               // (a function-like macro invocation before it is not included;
                               // an unclosed body runs to the end of the file, reported)
  Span name_span;
  Span params_span;            // between '(' and ')' of the parameter list, exclusive
  Span signature;              // decl.begin .. ')' of the parameter list, inclusive
  Span body;                   // '{' .. '}' inclusive (an unclosed body: '{' .. end of file,
                               // reported E101); empty for prototypes
};

struct GlobalVar {
  Span decl;                   // first qualifier .. ';' inclusive
  std::string qualifier;       // "__constant__", "__device__" or "__shared__" (file-scope)
  std::string type;
  std::string name;
  bool is_array = false;
  std::string array_extent;
  bool is_static = false;
};

struct TypeBlock {
  Span decl;                   // `typedef struct ... } NAME;` or `struct NAME { ... };` (also
                               // union / enum / class blocks); `typedef struct tag NAME;` is none
  std::string name;            // typedef name, or the struct tag ("" for an anonymous block)
};

struct Include {
  Span span;                   // the whole #include line (continuations and a trailing comment
                               // included), without the final '\n' (or "\r\n")
  std::string target;          // text between <> or ""
  bool is_system = false;      // <...>
};

struct Launch {
  Span statement;              // kernel name .. ';' inclusive (.. ')' when the ';' is missing,
                               // which is reported as GC2CL-E103)
  Span name_span;
  std::string kernel;
  std::vector<std::string> config;  // <<<...>>> split at top-level commas, each trimmed and
                                    // whitespace-normalised (line breaks -> one space)
  std::vector<Span> config_spans;
  std::vector<std::string> args;    // (...) split at top-level commas, trimmed, normalised
  std::vector<Span> arg_spans;
  int enclosing_function = -1;      // index into Structure::functions, -1 at file scope
};

struct Structure {
  std::vector<Function> functions;  // in source order
  std::vector<GlobalVar> globals;
  std::vector<TypeBlock> types;
  std::vector<Include> includes;
  std::vector<Launch> launches;
  // Unbalanced brackets, an unterminated launch, ... each located; the scan still returns what it
  // found before and after the problem. Codes (rule "engine/scan", severity error):
  //   GC2CL-E101 a bracket opened and never closed (says where it opened),
  //   GC2CL-E102 a closing bracket with nothing open to close,
  //   GC2CL-E103 a launch without an argument list or without its ';',
  //   GC2CL-E104 an unterminated block comment / string / char literal,
  //   GC2CL-E105 a malformed launch ('<<<' without a name or without '>>>'),
  //   GC2CL-E106 a file too large to scan, GC2CL-E100 too many problems (the rest are dropped).
  std::vector<Diagnostic> problems;
};

Structure scan_structure(const SourceText& source);

// Split `text` (a parameter or argument list, no enclosing brackets) at commas outside () [] {} <>
// (template angle brackets only after a cast keyword: static_cast<A, B> is one bracket, a < b, c > d
// are two items) and return trimmed spans indexing `code_view`. Whitespace-only `inside` gives no
// spans; an empty item between two commas gives an empty span.
std::vector<Span> split_top_level(const std::string& code_view, Span inside);

}  // namespace gc2cl
