// Test helper: sets GC2CL_* variables for one scope and restarts the runtime around it, so each
// test sees the configuration it asks for.
#ifndef GC2CL_TEST_ENV_H
#define GC2CL_TEST_ENV_H

#include <cstdlib>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "opencl_helper.h"

class ScopedEnv {
 public:
  using Vars = std::initializer_list<std::pair<std::string, std::string>>;
  explicit ScopedEnv(Vars vars) : m_vars(vars) {
    gc2cl::shutdown();
    for (auto& v : m_vars) {
      const char* old = std::getenv(v.first.c_str());
      m_old.emplace_back(old != nullptr, old ? old : "");
      setenv(v.first.c_str(), v.second.c_str(), 1);
    }
  }
  ~ScopedEnv() {
    gc2cl::shutdown();
    for (size_t i = 0; i < m_vars.size(); ++i) {
      if (m_old[i].first) {
        setenv(m_vars[i].first.c_str(), m_old[i].second.c_str(), 1);
      } else {
        unsetenv(m_vars[i].first.c_str());
      }
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::vector<std::pair<std::string, std::string>> m_vars;
  std::vector<std::pair<bool, std::string>> m_old;
};

inline const gc2cl::ProgramRef k_test_program{"test_kernels.cl", nullptr};

#endif  // GC2CL_TEST_ENV_H
