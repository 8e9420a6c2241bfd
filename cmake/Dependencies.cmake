# Every third-party dependency, found once, from Debian packages (tools/setup.sh installs them).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RE2 REQUIRED IMPORTED_TARGET re2)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCL REQUIRED)
if(GC2CL_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  # Debian's Catch2 keeps Catch.cmake (catch_discover_tests) beside its package config.
  list(APPEND CMAKE_MODULE_PATH ${Catch2_DIR})
endif()
# yaml-cpp 0.7 on Debian exports a plain "yaml-cpp" target; give it one stable name.
if(NOT TARGET gc2cl_yaml)
  add_library(gc2cl_yaml INTERFACE)
  target_link_libraries(gc2cl_yaml INTERFACE yaml-cpp)
endif()
