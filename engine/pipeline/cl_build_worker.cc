#include "pipeline/cl_build_worker.h"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "pipeline/build_check.h"
#include "pipeline/frame_stream.h"

namespace gc2cl {

namespace {

constexpr int k_fd = 3;

void injected_fault(const std::string& text) {
  const char* v = std::getenv("GC2CL_FAULT_CL_BUILD");
  if (v == nullptr) return;
  const std::string spec = v;
  const std::size_t colon = spec.find(':');
  if (colon == std::string::npos || colon + 1 == spec.size()) return;
  if (text.find(spec.substr(colon + 1)) == std::string::npos) return;
  const std::string kind = spec.substr(0, colon);
  if (kind == "crash") {
    signal(SIGSEGV, SIG_DFL);
    raise(SIGSEGV);
  } else if (kind == "hang") {
    for (;;) pause();
  }
}

}  // namespace

int run_cl_build_worker(const char* device_selector) {
  // A compiler that crashes here is reported by gc2cl; it must not also drop a core file into
  // the folder gc2cl runs in.
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  ClDeviceCompiler device(device_selector == nullptr ? "" : device_selector);
  const char* state = device.available() ? "ready" : device.selector_unmatched() ? "nomatch" : "unavailable";
  if (!write_frames(k_fd, {k_cl_worker_hello, state,
                           device.unavailable_reason(), device.device_name(), device.identity()})) {
    return 1;
  }
  FrameReader in(k_fd);
  for (;;) {
    std::string options, text;
    if (in.read(&options, Deadline::max()) != FrameReader::End::Ok ||
        in.read(&text, Deadline::max()) != FrameReader::End::Ok) {
      return 0;  // gc2cl closed the socket: done
    }
    injected_fault(text);
    std::string log;
    const bool ok = device.build(text, options, &log);
    if (!write_frames(k_fd, {ok ? "ok" : "fail", log})) return 0;
  }
}

}  // namespace gc2cl
