// The struct types device code needs: found in the TU or in the export headers it includes,
// selected by the identifiers device code uses (transitively), and emitted into the .cl. Also
// answers the kernel planner's questions about structs passed by value.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cuda_split.h"
#include "structure.h"
#include "translate/kernel_plan.h"

namespace gc2cl {

struct TypeDefinition {
  enum class Kind { Block, Alias, Macro } kind = Kind::Block;
  std::string name;
  std::string text;            // the block as written (+ a typedef line for `struct NAME {...};`)
  std::string body_code;       // code between the braces; an alias's aliased type; a macro's value
  std::string aliased;         // Alias: the type it names ("struct X_tag" -> "X_tag")
  bool from_tu = false;
  Span tu_span;                // when from_tu
  std::string origin;          // relative path it came from
  std::size_t order = 0;       // position in its file, for stable emission
};

class DeviceTypes : public TypeOracle {
 public:
  // Collects every braced type block, every `typedef OLD NEW;` alias and every file-scope object-
  // or function-like #define of the TU and of the headers it includes ("X.h" resolved against the
  // TU's folder and the export root), recursively through those headers.
  DeviceTypes(const SourceText& tu, const Structure& structure, const SplitOptions& options);

  bool is_known_struct(const std::string& type) const override;
  bool struct_has_pointers(const std::string& type) const override;
  int struct_size(const std::string& type) const override;
  std::string emx_data_type(const std::string& type) const override;
  // A bool member, directly or in a member struct: OpenCL C leaves its size to the device, so such
  // a struct cannot live in memory the host writes.
  bool struct_has_bool(const std::string& type) const;

  // The definitions needed by code that uses `identifiers` (types, aliases and macros, closed over
  // what their own text uses), dependencies first; header definitions first, then the TU's in
  // source order.
  std::vector<const TypeDefinition*> needed(const std::set<std::string>& identifiers) const;

 private:
  void add_file(const SourceText& text, const Structure& structure, bool from_tu,
                const std::string& origin, std::size_t file_rank);
  void add_aliases(const SourceText& text, const Structure& structure, bool from_tu,
                   const std::string& origin, std::size_t file_rank);
  void add_macros(const SourceText& text, const Structure& structure, bool from_tu,
                  const std::string& origin, std::size_t file_rank);
  void add(TypeDefinition def);
  // `type` with aliases followed to the struct they name.
  std::string resolve(const std::string& type) const;
  std::map<std::string, TypeDefinition> m_types;
  std::vector<std::string> m_order;  // names in emission order
};

// Every identifier occurring in the code bytes of `span`.
void collect_identifiers(const std::string& code, Span span, std::set<std::string>* out);

}  // namespace gc2cl
