# gc2cl_link_catch_main(<target>): links the one compiled Catch2 main into a unit-test executable.
# The Catch2 main is the slowest file of the suites to compile; compiling it once instead of once
# per test executable saves minutes in every build (Release, sanitizer, fuzz).
function(gc2cl_link_catch_main target)
  if(NOT TARGET gc2cl_catch_main)
    add_library(gc2cl_catch_main STATIC ${PROJECT_SOURCE_DIR}/tests/catch_main.cc)
    target_link_libraries(gc2cl_catch_main PUBLIC Catch2::Catch2)
  endif()
  target_link_libraries(${target} PRIVATE gc2cl_catch_main)
endfunction()
