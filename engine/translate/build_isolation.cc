#include "translate/build_isolation.h"

#include "translate/kernel_status.h"

namespace gc2cl {
namespace {

std::string first_line(const std::string& log) {
  const std::size_t nl = log.find('\n');
  return nl == std::string::npos ? log : log.substr(0, nl);
}

void downgrade(KernelRecord* k, const std::string& log) {
  k->status = "unsupported";
  k->reason = "the OpenCL build fails: " + first_line(log);
  k->cl_file.clear();
}

}  // namespace

IsolationResult isolate_unbuildable_kernels(const std::string& cl_text, const ClBuilder& build,
                                            std::vector<KernelRecord>* kernels) {
  IsolationResult r;
  std::string log;
  if (build(cl_text, &log)) {
    r.built = true;
    r.cl_text = cl_text;
    return r;
  }
  r.log = log;
  std::vector<std::string> translated;
  for (const KernelRecord& k : *kernels)
    if (k.status == "translated") translated.push_back(k.name);
  for (const std::string& name : translated) {
    std::vector<std::string> others;
    for (const std::string& o : translated)
      if (o != name) others.push_back(o);
    std::string alone_log;
    if (!build(omit_device_functions(cl_text, others, "isolation build"), &alone_log)) {
      r.failing.push_back(name);
      for (KernelRecord& k : *kernels)
        if (k.name == name) downgrade(&k, alone_log);
    }
  }
  r.cl_text = omit_device_functions(cl_text, r.failing, "the OpenCL build fails (see the report)");
  std::string final_log;
  r.built = build(r.cl_text, &final_log);
  if (!r.built) {
    // Something shared (a helper, a type) fails: nothing in this file can be counted as built.
    for (KernelRecord& k : *kernels)
      if (k.status == "translated") {
        r.failing.push_back(k.name);
        downgrade(&k, final_log);
      }
  }
  return r;
}

}  // namespace gc2cl
