// Whether a program's kernels observe nothing of their launch's block structure but the global
// thread index: then the work-items of a CUDA block need not share an OpenCL work-group, and a
// launch over sub-devices may run narrower work-groups (launch_geometry.h, narrow_for_clusters)
// with the same results. Read from the program's OpenCL C source, conservatively: any name that
// exposes work-groups, local memory or synchronisation, or an #include other than gc2cl_device.h
// (whose helpers derive everything from the physical geometry consistently), says no.
#ifndef GC2CL_RUNTIME_BLOCK_STRUCTURE_SCAN_H
#define GC2CL_RUNTIME_BLOCK_STRUCTURE_SCAN_H

#include <string>

namespace gc2cl {

// `reason` (optional) receives the first name or line that rules it out.
bool observes_only_global_index(const std::string& source, std::string* reason = nullptr);

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_BLOCK_STRUCTURE_SCAN_H
