// The headers an OpenCL build of a text can read, for the verification cache's key: every
// `#include` line of the text and of the headers it reaches (whatever #if surrounds them, so the
// set can only be larger than the preprocessor's), resolved in the build's -I folders in order,
// with the resolved path and bytes of each, or "absent" for a name found in none (PoCL's own
// headers: the device identity stands for those).
#pragma once
#include <string>
#include <vector>

namespace gc2cl {

// Appends the closure to `key`; false when it cannot be known (an `#include MACRO`, a file that
// cannot be read), so the build must not be cached.
bool append_cl_include_closure(const std::string& text, const std::vector<std::string>& include_dirs,
                               std::string* key);

}  // namespace gc2cl
