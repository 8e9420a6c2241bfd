#include "pipeline/sdk_headers.h"

#include <utility>

namespace gc2cl {

std::string sdk_of_header(const std::string& header) {
  // Prefix match: "sf_runtime/" covers the whole Stateflow runtime folder; a leading '*' matches
  // the end of the name instead.
  static const std::pair<const char*, const char*> k_sdk[] = {
      {"mex.h", "MATLAB (MEX target)"},         {"emlrt.h", "MATLAB (MEX target)"},
      {"matrix.h", "MATLAB (MEX target)"},      {"mwmathutil.h", "MATLAB (MEX target)"},
      {"covrt.h", "MATLAB (coverage runtime)"}, {"blas.h", "MATLAB (MEX BLAS)"},
      {"lapack.h", "MATLAB (MEX LAPACK)"},      {"mwstringutil.h", "MATLAB (MEX target)"},
      {"simstruc.h", "Simulink (S-function target)"},
      {"simstruc_types.h", "Simulink (S-function target)"},
      {"sf_runtime/", "Simulink (S-function target)"},
      {"simtarget/", "Simulink (S-function target)"},
      {"slccrt.h", "Simulink (S-function target)"},
      {"slsv_diagnostic_codegen_c_api.h", "Simulink (S-function target)"},
      {"cudnn.h", "cuDNN (deep-learning target)"},
      {"NvInfer.h", "TensorRT (deep-learning target)"},
      {"NvInferRuntime.h", "TensorRT (deep-learning target)"},
      {"NvInferPlugin.h", "TensorRT (deep-learning target)"},
      {"NvOnnxParser.h", "TensorRT (deep-learning target)"},
      {"NvInferVersion.h", "TensorRT (deep-learning target)"},
      // The toolboxes' prebuilt shared libraries (Computer Vision's insertShapeUtilsCore_api.hpp).
      {"*Core_api.hpp", "MATLAB (toolbox shared library)"},
      {"rclcpp/", "ROS 2"},
      {"rcl/", "ROS 2"},
      {"rmw/", "ROS 2"},
      {"rcutils/", "ROS 2"},
      {"rosidl_runtime_cpp/", "ROS 2"},
      {"cusparse.h", "cuSPARSE (not mapped)"},
      {"curand.h", "cuRAND (not mapped)"},
      {"npp.h", "NPP (not mapped)"},
      {"opencv2/", "OpenCV"},
      {"ros/", "ROS"},
      {"thrust/", "Thrust (not mapped)"},
      {"cub/", "CUB (not mapped)"},
      {"cuda.h", "CUDA driver API (not mapped)"},
      {"cnn_exec.hpp", "deep-learning runtime (cuDNN/TensorRT)"},
      {"cnn_api.hpp", "deep-learning runtime (cuDNN/TensorRT)"},
  };
  for (const auto& [prefix, sdk] : k_sdk) {
    const std::string p = prefix;
    if (header == p || (p.back() == '/' && header.compare(0, p.size(), p) == 0)) return sdk;
    if (p[0] == '*' && header.size() >= p.size() &&
        header.compare(header.size() - (p.size() - 1), p.size() - 1, p, 1) == 0)
      return sdk;
  }
  return "";
}

std::string missing_header(const std::string& message) {
  // gcc: "NAME: No such file or directory"; clang: "'NAME' file not found"
  static const std::string k_gcc = ": No such file or directory";
  const std::size_t g = message.find(k_gcc);
  if (g != std::string::npos) return message.substr(0, g);
  static const std::string k_clang = "' file not found";
  const std::size_t c = message.find(k_clang);
  if (c != std::string::npos && !message.empty() && message[0] == '\'') return message.substr(1, c - 1);
  return "";
}

}  // namespace gc2cl
