// Headers that belong to MATLAB, Simulink or another vendor's SDK rather than to gc2cl: a host
// TU that fails only because one of them is missing is not a translation error. The export then
// needs that SDK on the host side (a MEX or S-function target, a cuDNN network).
#pragma once
#include <string>

namespace gc2cl {

// "MATLAB (MEX target)", "Simulink (S-function target)", "cuDNN", ... for a header the host
// compiler could not find; "" when gc2cl should have provided it (or nobody knows it).
std::string sdk_of_header(const std::string& header);

// The header named by a compiler's "fatal error: NAME: No such file or directory" (gcc) or
// "fatal error: 'NAME' file not found" (clang) line; "" when `message` is not one.
std::string missing_header(const std::string& message);

}  // namespace gc2cl
