// Entry points of an export as `gc2cl verify` drives them: the prototype read from the export's
// header (the function named like its header, GPU Coder's convention), each parameter classified
// by what the harness must do with it (scalars, fixed-size arrays, *_data + *_size pairs,
// pointers to scalar outputs, emxArrays, structs of scalars, arrays and structs, MEX stacks).
// Parameters verify cannot drive (structs holding pointers or emxArrays, cell array inputs) leave
// the entry point `unsupported`, with the reason, rather than being guessed at.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "diagnostic.h"

namespace gc2cl {

enum class ElemType { F64, F32, I8, U8, I16, U16, I32, U32, I64, U64, Bool, F16 };  // F16: IEEE half bits

struct ElemInfo {
  ElemType type;
  std::size_t bytes;
  bool is_float;
  bool is_signed;
};
ElemInfo elem_info(ElemType t);
const char* elem_name(ElemType t);
// "real_T" -> F64 ...; false for a type verify does not know (structs, emxArrays).
bool elem_type_of(const std::string& c_type, ElemType* out, int* lanes);

struct EntryParam {
  enum class Role {
    ScalarIn,     // T x
    ArrayIn,      // const T x[N]; const T x[] (sized by another parameter): 4096 elements
    InOut,        // T x[N], T x[] (4096) or T *x: initialised with inputs, compared after the call
    DataOut,      // T x_data[] with its T x_size[K]: compared up to prod(size)
    SizeOut,      // the x_size[K] of a DataOut
    Workspace,    // GPU Coder's `NAMEStackData *SD`, a MEX `const emlrtStack *sp`: zeroed, not compared
    VarIn,        // const T x_data[] with its const int32_T x_size[K]: sizes then prod(sizes) elements
    SizeIn,       // the x_size[K] of a VarIn (read from the file with it, takes no bytes of its own)
    EmxIn,        // const emxArray_T *x: numDimensions sizes then the elements, built by the harness
    EmxOut,       // emxArray_T *x the code sizes (emxEnsureCapacity): handed in empty, compared after
    EmxInOut,     // emxArray_T *x the code does not size: read like EmxIn, compared like EmxOut
  };
  std::string name;
  std::string c_type;    // the spelling of the prototype ("real_T")
  std::string extent;    // "13" or "2][3" as written; "" for a scalar
  ElemType elem = ElemType::F64;
  Role role = Role::ScalarIn;
  std::uint64_t count = 1;       // elements (complex: 2 per value); DataOut: capacity
  int pointer_depth = 0;
  int size_param = -1;           // DataOut: index of its SizeOut
  // A struct (GPU Coder's structN_T, a Simulink bus): one record per element, read and compared
  // leaf by leaf. Its fields flattened, nested structs and fixed arrays included: `path` is the
  // member access (".pose.Position"), `count` the elements of that leaf (complex: 2 per value).
  struct Leaf {
    std::string path;
    ElemType elem;
    std::uint64_t count;
  };
  std::vector<Leaf> fields;
  // VarIn, EmxIn, EmxOut: per dimension the fixed extent the code implies, or -1 where the code
  // reads the size (those take the run's length); EmxIn/EmxOut: the element's C spelling.
  std::vector<int> dims;
  std::string data_type;
  // An EmxOut that is a cell array of arrays (emxArray of `cell_wrap_N { emxArray_T *f1; }`):
  // the cell type; data_type is then the element type of every cell's array.
  std::string cell_type;
  // An array the entry point passes to a kernel as it is (MEX code for gpuArray I/O takes device
  // pointers): the harness hands it a cudaMalloc'd copy and copies an output back after the call.
  bool on_device = false;
  // EmxIn/EmxOut/EmxInOut held as a `coder::array<T, N> &` (R2020b+ C++ output) instead of an
  // emxArray: the harness sizes it with set_size and reads it through size(k) and data().
  bool coder_array = false;
  // A global the entry point reads or writes instead of an argument (an ERT model's MODEL_U).
  std::string global_name;
  // The default value(s) of the MATLAB function's `arguments` block, which GPU Coder copies into
  // comments (`// 'f:12' fs (1,1) double = 1000`, `= [1 300]`): inputs inside the function's
  // domain, for the coverage search. Empty when the source declares none.
  std::vector<double> defaults;
};

struct EntryPoint {
  std::string name;
  std::string header;       // relative to the export; "" for an entry point found in a .cu only
  std::string prototype;    // header == "": the declaration the harness writes itself
  std::vector<std::string> type_headers;  // header == "": the export's *_types.h, for the prototype
  int line = 0;
  std::string return_type;  // "void" or a scalar type
  ElemType return_elem = ElemType::F64;
  std::vector<EntryParam> params;
  std::string unsupported;  // why verify cannot drive it ("" = it can)
  // A function with a header of its own name that is not the project's entry point (GPU Coder
  // gives internal functions headers too): verified only when `--entry` names it.
  bool internal = false;
  // A Simulink model exported with the ERT target: no arguments, but the root inports and
  // outports in the globals MODEL_U and MODEL_Y (params[0] and params[1], `global_name` set),
  // driven as MODEL_initialize(); inputs into MODEL_U; MODEL_step(); MODEL_Y out; MODEL_terminate().
  bool model_step = false;
};

// Every entry point of the export (sorted by name), with `unsupported` set where needed. An
// export without entry headers (a hand-made case) falls back to each top-level NAME.cu's
// non-static host function NAME. An export with a PROJECT_initialize.h has the entry point
// PROJECT, plus every function its example main calls as `main_NAME()` or its MEX gateway declares
// as `NAME_api`; the other functions are marked `internal`. Headers and sources are looked for in
// the export folder and its src/ and include/ (export_layout.h). The capacity of a *_data parameter is the
// largest `NAME[N]` the export declares for it (its example main, its kernels), else the size of
// its `gpu_NAME` allocation, else 1 Mi elements.
std::vector<EntryPoint> find_entry_points(const std::string& export_dir,
                                          std::vector<Diagnostic>* diagnostics);

// An export of a Simulink model with the ERT target: a header MODEL.h declaring MODEL_step(void)
// and the globals MODEL_U / MODEL_Y of the model's ExtU_MODEL_T / ExtY_MODEL_T. One entry point
// named MODEL with model_step set; none when the export is not such a model.
std::vector<EntryPoint> find_model_entry_points(const std::string& export_dir);

// GPU Coder's project name, from its PROJECT_initialize.h (in any source folder); "" for none.
std::string project_name(const std::string& export_dir);

}  // namespace gc2cl
