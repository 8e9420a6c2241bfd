// Which missing headers belong to an SDK gc2cl cannot ship (a note, not a gc2cl failure).
#include <catch2/catch.hpp>

#include "pipeline/sdk_headers.h"

using namespace gc2cl;

TEST_CASE("sdk_of_header names the SDK of exact, folder and suffix entries", "[check]") {
  CHECK(sdk_of_header("mex.h") == "MATLAB (MEX target)");
  CHECK(sdk_of_header("NvInferVersion.h") == "TensorRT (deep-learning target)");
  CHECK(sdk_of_header("sf_runtime/sf_runtime_errors.h") == "Simulink (S-function target)");
  CHECK(sdk_of_header("rclcpp/rclcpp.hpp") == "ROS 2");
  CHECK(sdk_of_header("rmw/types.h") == "ROS 2");
  CHECK(sdk_of_header("insertShapeUtilsCore_api.hpp") == "MATLAB (toolbox shared library)");
  CHECK(sdk_of_header("my_export_types.h").empty());
  CHECK(sdk_of_header("Core_api.hpp.bak").empty());
  CHECK(sdk_of_header("rclcpp_helpers.h").empty());
}

TEST_CASE("missing_header reads gcc and clang messages", "[check]") {
  CHECK(missing_header("NvInferVersion.h: No such file or directory") == "NvInferVersion.h");
  CHECK(missing_header("'rclcpp/rclcpp.hpp' file not found") == "rclcpp/rclcpp.hpp");
  CHECK(missing_header("expected ';' before '}'").empty());
}
