# The gc2cl engine library (one concept per file; sources discovered by folder so that adding a
# file needs no edit here) and the thin `gc2cl` command line.
set(engine_areas . rules pipeline translate verify doctor)

set(engine_sources "")
foreach(area IN LISTS engine_areas)
  file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cc)
  list(FILTER area_sources EXCLUDE REGEX "(_test|/main|/test_main)\\.cc$")
  list(APPEND engine_sources ${area_sources})
endforeach()

add_library(gc2cl_engine STATIC ${engine_sources})
add_library(gc2cl::engine ALIAS gc2cl_engine)
target_include_directories(gc2cl_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc2cl_engine PUBLIC gc2cl_re2 gc2cl_yaml nlohmann_json::nlohmann_json
                                          Threads::Threads)
# Where the built-in rulesets and helper runtime live in a source checkout; an installed gc2cl
# finds them relative to its executable instead.
target_compile_definitions(gc2cl_engine PRIVATE
  GC2CL_SOURCE_ROOT="${PROJECT_SOURCE_DIR}"
  GC2CL_VERSION="${PROJECT_VERSION}")
# `gc2cl verify` links translated code with the runtime of this build (static libraries, in order).
if("helper_runtime" IN_LIST GC2CL_COMPONENTS)
  target_compile_definitions(gc2cl_engine PRIVATE
    "GC2CL_RUNTIME_LIBRARIES=\"$<TARGET_FILE:gc2cl_runtime>|$<TARGET_FILE:gc2cl_runtime_core>\"")
  if(GC2CL_SANITIZE)  # an instrumented runtime links only with the sanitizer runtimes
    target_compile_definitions(gc2cl_engine PRIVATE
      "GC2CL_RUNTIME_LINK_FLAGS=\"-fsanitize=${GC2CL_SANITIZE}\"")
  endif()
endif()
gc2cl_warnings(gc2cl_engine)

# Review outputs (HTML page, SARIF, annotated diff) live in their own library.
add_subdirectory(review)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
  # The command line: main.cc and engine/cli (CLI11), in the executable only.
  file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
  add_executable(gc2cl main.cc ${cli_sources})
  target_link_libraries(gc2cl PRIVATE gc2cl_engine gc2cl_review CLI11::CLI11)
  if("helper_runtime" IN_LIST GC2CL_COMPONENTS)
    add_dependencies(gc2cl gc2cl_runtime)  # what `gc2cl verify` links translated code with
  endif()
  gc2cl_warnings(gc2cl)
  if(gc2cl_static_deps)
    # The C++ runtime too: it loads nothing that shares C++ objects with it (libOpenCL, dlopen'ed
    # for verification, is a C API).
    target_link_options(gc2cl PRIVATE -static-libstdc++ -static-libgcc)
  endif()
  # Shell completions and the man page, written by the gc2cl just built from its own command
  # definitions (cmake/Install.cmake installs them).
  set(GC2CL_DOCS_DIR ${PROJECT_BINARY_DIR}/share CACHE INTERNAL "")
  set(gc2cl_docs ${GC2CL_DOCS_DIR}/bash-completion/gc2cl ${GC2CL_DOCS_DIR}/zsh/_gc2cl
                 ${GC2CL_DOCS_DIR}/man/gc2cl.1)
  add_custom_command(
    OUTPUT ${gc2cl_docs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${GC2CL_DOCS_DIR}/bash-completion ${GC2CL_DOCS_DIR}/zsh
            ${GC2CL_DOCS_DIR}/man
    COMMAND gc2cl __completion bash -o ${GC2CL_DOCS_DIR}/bash-completion/gc2cl
    COMMAND gc2cl __completion zsh -o ${GC2CL_DOCS_DIR}/zsh/_gc2cl
    COMMAND gc2cl __man -o ${GC2CL_DOCS_DIR}/man/gc2cl.1
    DEPENDS gc2cl
    COMMENT "gc2cl: shell completions and man page"
    VERBATIM)
  add_custom_target(gc2cl_docs ALL DEPENDS ${gc2cl_docs})
endif()

# One test executable per area, so a half-finished area does not stop the others' tests building.
if(GC2CL_BUILD_TESTS)
  foreach(area IN LISTS engine_areas)
    file(GLOB area_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*_test.cc)
    if(area_tests)
      if(area STREQUAL ".")
        set(test_target engine_core_tests)
      else()
        set(test_target engine_${area}_tests)
      endif()
      add_executable(${test_target} ${area_tests})
      gc2cl_link_catch_main(${test_target})
      target_link_libraries(${test_target} PRIVATE gc2cl_engine Catch2::Catch2)
      target_compile_definitions(${test_target} PRIVATE GC2CL_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
      gc2cl_warnings(${test_target})
      catch_discover_tests(${test_target} TEST_PREFIX "${test_target}:")
    endif()
  endforeach()
endif()
