# Ecosystem suite: the review library (unit tests), the HTML page in a real headless browser, SARIF
# against the official schema, the installed CMake package with gc2cl_translate(), and the
# "write your first rule" guide executed as written. Script tests exit 77 (skipped) when their
# tool (chromium, npm registry, OpenCL, the gc2cl binary) is missing.

# Until engine/CMakeLists.txt adds `add_subdirectory(review)`, build the library from here.
if(NOT TARGET gc2cl_review AND TARGET gc2cl_engine)
  add_subdirectory(${PROJECT_SOURCE_DIR}/engine/review ${CMAKE_BINARY_DIR}/engine/review)
endif()
if(NOT TARGET gc2cl_review)
  message(STATUS "tests/ecosystem: gc2cl_review not available, suite skipped")
  return()
endif()

add_library(ecosystem_fixture STATIC review_fixture.cc)
target_link_libraries(ecosystem_fixture PUBLIC gc2cl_review PRIVATE nlohmann_json::nlohmann_json)
gc2cl_warnings(ecosystem_fixture)

add_executable(ecosystem_tests review_test.cc review_cli_test.cc)
gc2cl_link_catch_main(ecosystem_tests)
target_link_libraries(ecosystem_tests PRIVATE gc2cl_review ecosystem_fixture Catch2::Catch2)
target_compile_definitions(ecosystem_tests PRIVATE ECO_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gc2cl_warnings(ecosystem_tests)
catch_discover_tests(ecosystem_tests TEST_PREFIX "ecosystem:")

add_executable(review_render review_render.cc)
target_link_libraries(review_render PRIVATE gc2cl_review ecosystem_fixture)
gc2cl_warnings(review_render)

set(eco_scripts ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
# Shared state for script tests (npm packages, staged install) lives in the build tree.
set(eco_work ${CMAKE_CURRENT_BINARY_DIR}/work)

function(eco_script_test name)
  add_test(NAME ecosystem:${name} COMMAND bash ${eco_scripts}/${name}.sh ${ARGN})
  set_tests_properties(ecosystem:${name} PROPERTIES SKIP_RETURN_CODE ${GC2CL_SKIP_RETURN_CODE}
                                                     TIMEOUT 600)
endfunction()

eco_script_test(review_browser $<TARGET_FILE:review_render> ${eco_work}/browser)
eco_script_test(sarif_schema $<TARGET_FILE:review_render> ${eco_work}/sarif)
eco_script_test(cmake_package ${CMAKE_BINARY_DIR} ${eco_work}/package
                ${PROJECT_SOURCE_DIR}/examples/cmake_project)
# Its run needs the OpenCL device: in CI (GC2CL_REQUIRE_DEVICE=1) a skip is a failure.
set_tests_properties(ecosystem:cmake_package PROPERTIES SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})

# The gc2cl binary is engine/main.cc's target; until it exists the script tests that need it skip.
if(TARGET gc2cl)
  set(eco_gc2cl $<TARGET_FILE:gc2cl>)
else()
  set(eco_gc2cl ${CMAKE_BINARY_DIR}/engine/gc2cl)
endif()
eco_script_test(first_rule ${eco_gc2cl} ${PROJECT_SOURCE_DIR}/docs/write-your-first-rule.md
                ${PROJECT_SOURCE_DIR}/examples/cmake_project/export/scale/rtwtypes.h
                ${eco_work}/first_rule)
eco_script_test(review_e2e ${eco_gc2cl} $<TARGET_FILE:review_render>
                ${CMAKE_CURRENT_SOURCE_DIR}/data/review_export
                ${PROJECT_SOURCE_DIR}/rulesets/gpucoder ${eco_work}/review_e2e)
