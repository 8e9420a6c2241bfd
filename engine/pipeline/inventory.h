// Inventory: the export folder walked in a deterministic (sorted) order, never following
// symlinks, each file classified (CUDA TU, header, example main, PTX blob, copied, symlink).
#pragma once
#include <string>
#include <vector>

#include "diagnostic.h"

namespace gc2cl {

// MathWorksRuntime: MW*.cu/.cpp/.hpp/.h runtime sources (pipeline/mathworks_runtime.h).
enum class FileKind { CudaTu, Header, ExampleMain, PtxBlob, MathWorksRuntime, Copied, Symlink };

struct InventoryEntry {
  std::string relative_path;  // '/'-separated, relative to the export root
  FileKind kind = FileKind::Copied;
};

struct Inventory {
  bool ok = false;
  std::vector<InventoryEntry> files;     // sorted by relative_path
  std::vector<Diagnostic> diagnostics;   // GC2CL-W025 symlinks, GC2CL-W026 PTX blobs
  std::vector<Diagnostic> errors;        // GC2CL-E020 unreadable export, GC2CL-E023 own output
};

Inventory take_inventory(const std::string& export_dir);
FileKind classify_path(const std::string& relative_path);
const char* file_kind_name(FileKind kind);  // "cuda_tu", "header", ...

}  // namespace gc2cl
