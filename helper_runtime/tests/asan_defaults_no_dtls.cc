// AddressSanitizer defaults for the cuFFT test binary only (unused without ASan): do not track
// dynamic TLS blocks (__tls_get_addr). With the GCC 12 sanitizer runtime and glibc 2.36 on Debian
// 12, LeakSanitizer's exit-time scan of those blocks reads a bogus range after clFFT and PoCL have
// run and crashes ("Tracer caught signal 11"), with no ASan report before it. Options given in
// ASAN_OPTIONS still override these.
extern "C" const char* __asan_default_options() { return "intercept_tls_get_addr=0"; }
