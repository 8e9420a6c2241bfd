// Pinning of PoCL's CPU worker threads (POCL_AFFINITY=1: worker i runs only on CPU i), decided
// before the first OpenCL call. Unpinned, Linux often wakes a launch's second worker on the CPU
// where the first one already runs (the other CPU is busy with the enqueuing host thread at that
// instant) and leaves it queued there until the first finishes its share: on 2 cores the two
// sub-devices of a launch then ran one after the other in about half the cycles (helper_runtime/
// README.md, "Worker threads pinned to cores").
#ifndef GC2CL_RUNTIME_WORKER_PINNING_H
#define GC2CL_RUNTIME_WORKER_PINNING_H

#include <string>
#include <vector>

#include "runtime_config.h"

namespace gc2cl {

struct WorkerPinning {
  bool pinned = false;  // PoCL's workers will be pinned (set here or by the user's POCL_AFFINITY)
  bool set_here = false;  // this process set POCL_AFFINITY=1
  std::string reason;   // why, in a few words
};

// Pure: from GC2CL_PIN_WORKERS (`enabled`), PoCL's own variables, the CPUs the process may run on
// (`allowed[i]`: CPU i is in its affinity mask) and the number of online CPUs. Pins only where the
// process may use exactly CPUs 0 to N-1 for PoCL's N workers: a CPU outside the mask would make
// pthread_setaffinity_np fail inside PoCL, which aborts the process, and fewer workers than usable
// CPUs would confine the process to the first ones.
WorkerPinning decide_worker_pinning(EnvLookup lookup, bool enabled, const std::vector<bool>& allowed,
                                    unsigned online_cpus);

// Decides once per process (reading the real environment and affinity mask) and sets
// POCL_AFFINITY=1 when it pins; later calls return the first decision. Call before the first
// OpenCL call: PoCL reads the variable when it starts its workers.
const WorkerPinning& apply_worker_pinning(bool enabled);

}  // namespace gc2cl

#endif  // GC2CL_RUNTIME_WORKER_PINNING_H
