// What the last failing cuBLAS / cuFFT / cuSOLVER emulation call on this thread said about its
// failure (those libraries answer with a bare status code; this is the text behind it).
#ifndef GC2CL_LIBRARY_DETAIL_H
#define GC2CL_LIBRARY_DETAIL_H

namespace gc2cl {
// Empty when no library call failed yet on this thread. Valid until the next library call fails.
const char* library_error_detail();
}  // namespace gc2cl

#endif  // GC2CL_LIBRARY_DETAIL_H
