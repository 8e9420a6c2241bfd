# A user project that keeps a GPU Coder export as its source and builds the OpenCL translation:
# gc2cl runs at build time, so editing export/scale/*.cu and rebuilding re-translates.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<gc2cl install prefix> && cmake --build build
#   build/scale_demo
cmake_minimum_required(VERSION 3.20)
project(gc2cl_cmake_example LANGUAGES C CXX)

find_package(gc2cl 0.1 REQUIRED COMPONENTS translator runtime)

gc2cl_translate(scale EXPORT_DIR export/scale TARGET_PROFILE pocl-cpu)

add_executable(scale_demo main.cpp)
target_link_libraries(scale_demo PRIVATE scale)
gc2cl_copy_kernels(scale_demo scale)
