// How one __global__ kernel crosses the host/device boundary: its OpenCL name and signature, the
// role of each parameter (buffer, scalar, struct by value, flattened emxArray, packed), the packed
// struct, the extra __constant table arguments and the reqd_work_group_size hint.
#pragma once
#include <string>
#include <vector>

#include "cuda_split.h"
#include "structure.h"
#include "translate/arg_packing.h"
#include "translate/type_map.h"

namespace gc2cl {

enum class ParamRole {
  Buffer,         // pointer or array -> __global [const] T *
  Scalar,         // by value
  StructByValue,  // a struct without pointers, by value (type inlined into the .cl)
  EmxData,        // emxArray by value: only its data pointer crosses, as NAME_data
  ResidentEmxData,  // pointer to a device-resident emxArray (R2019b): its data pointer, NAME_data
  ResidentEmxSize,  // ... and its size pointer, NAME_size
  CoderArrayData,  // coder::gpu_array<T, N> / coder::array<T, N> by value (R2023b+): NAME_data
  CoderArraySize,  // ... and each of its N sizes by value, NAME_size0 .. NAME_size{N-1}
  PackedSlot,     // the one __global const K_args *gc2cl_args parameter
  ConstantTable,  // a __constant__ table filled at run time: __constant T *NAME
};

struct BoundaryParam {
  ParamRole role = ParamRole::Scalar;
  std::string name;          // OpenCL parameter name
  std::string cuda_type;     // base type as declared
  std::string cl_decl;       // the parameter as written in the .cl signature
  std::string host_type;     // scalar_arg<T> / static_cast<T> type on the host
  int launch_arg = -1;       // index of the launch argument it takes, -1 for generated ones
  int bytes = 8;
  std::string symbol_bytes;  // ConstantTable: "sizeof(T[N])", the symbol buffer's size
  int dimension = -1;        // CoderArraySize: which size
};

// A coder::gpu_array / coder::array kernel parameter: NAME[i] -> NAME_data[i], NAME.size(k) ->
// NAME_sizek.
struct CoderArrayParam {
  std::string name;
  int rank = 0;
};

struct ConstantTableUse {
  std::string name;          // the __constant__ symbol
  std::string type;          // element type
  std::string extent;        // array extent ("" for a scalar symbol)
  bool writable = false;     // a __device__ variable: __global, not __constant
};

struct KernelPlan {
  int function_index = -1;
  std::string cl_name;
  std::string cuda_name;
  std::vector<BoundaryParam> params;   // OpenCL order
  std::vector<std::string> packed_names;  // scalars moved into the packed struct, in decl order
  std::vector<std::string> packed_types;  // their declared types (const included), same order
  std::vector<int> packed_launch_args;    // launch-argument index of each packed scalar
  std::vector<std::string> packed_host_types;
  bool packed = false;
  PackedLayout layout;
  std::vector<std::string> emx_names;  // emxArray params flattened to NAME_data
  std::vector<std::string> resident_emx_names;  // NAME->data / NAME->size -> NAME_data / NAME_size
  std::vector<CoderArrayParam> coder_arrays;
  std::vector<std::string> half_buffers;  // half pointer/array parameters (half_storage.h)
  std::vector<std::string> half_emx;      // half emxArrays by value (among emx_names)
  std::string reqd_work_group_size;    // "32, 1, 1" or ""
  int cuda_param_count = 0;
  std::vector<std::string> unsupported;  // reasons this kernel cannot be translated
  KernelRecord record;
};

// Classifies the parameters and decides packing. `struct_is_plain(type)` says whether a struct type
// used by value is known and holds no pointers; `struct_size(type)` gives its size (0 unknown).
struct TypeOracle {
  virtual ~TypeOracle() = default;
  virtual bool is_known_struct(const std::string& type) const = 0;
  virtual bool struct_has_pointers(const std::string& type) const = 0;
  virtual int struct_size(const std::string& type) const = 0;
  // The element type of an emxArray struct (its `T *data;` beside `int32_T *size;`), whatever the
  // struct is called: Simulink ERT suffixes the model's name (emxArray_real_T_model_T). "" when
  // `type` is not such a struct or is not defined.
  virtual std::string emx_data_type(const std::string& type) const = 0;
};

KernelPlan plan_kernel(const Function& kernel, int function_index, const std::string& cl_name,
                       const std::vector<ConstantTableUse>& tables, const TypeOracle& types,
                       const SplitOptions& options, int line);

// The `__kernel ... void NAME(params)` text (no body).
std::string kernel_signature_cl(const KernelPlan& plan);
// The locals a packed kernel unpacks at the top of its body ("" when not packed).
std::string kernel_unpack_prologue(const KernelPlan& plan, const std::string& indent);

// The block size of a literal launch config ("dim3(32U, 1U, 1U)", "256U"), "" when not literal.
std::string literal_block(const std::string& config);

}  // namespace gc2cl
