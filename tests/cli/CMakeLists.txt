# CLI tests: the built `gc2cl` binary end to end (exit codes, input untouched, no partial output,
# out-dir refusals, --dry-run, determinism, --diff accepted by patch and git apply), the bounded
# cache folder (`gc2cl cache`), --help/help COMMAND/typed-option errors and the generated completions
# and man page, doctor/--device/progress, and the bad-input suite of tests/cli/bad_input.
if(NOT TARGET gc2cl)
  message(STATUS "tests/cli: no gc2cl target, CLI tests not added")
  return()
endif()

add_test(NAME cli:end-to-end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:gc2cl>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli:end-to-end PROPERTIES LABELS "cli" TIMEOUT 300)

add_test(NAME cli:translate-check
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_test.sh $<TARGET_FILE:gc2cl>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli:translate-check PROPERTIES LABELS "cli" TIMEOUT 300 SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})

add_test(NAME cli:export-shapes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_shapes_test.sh $<TARGET_FILE:gc2cl>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli:export-shapes PROPERTIES LABELS "cli" TIMEOUT 300 SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})

add_test(NAME cli:rules-tools
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rules_tools_test.sh $<TARGET_FILE:gc2cl>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli:rules-tools PROPERTIES LABELS "cli" TIMEOUT 300)

add_test(NAME cli:jobs-and-noise
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/jobs_test.sh $<TARGET_FILE:gc2cl>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli:jobs-and-noise PROPERTIES LABELS "cli" TIMEOUT 600)

add_test(NAME cli:cache-bound
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cache_test.sh $<TARGET_FILE:gc2cl>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli:cache-bound PROPERTIES LABELS "cli" TIMEOUT 300)

add_test(NAME cli:help-and-completion
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/help_test.sh $<TARGET_FILE:gc2cl>
                 ${PROJECT_SOURCE_DIR} ${GC2CL_DOCS_DIR})
set_tests_properties(cli:help-and-completion PROPERTIES LABELS "cli" TIMEOUT 120)

add_test(NAME cli:doctor-device-progress
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doctor_test.sh $<TARGET_FILE:gc2cl>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli:doctor-device-progress PROPERTIES LABELS "cli" TIMEOUT 300
                     SKIP_RETURN_CODE ${GC2CL_DEVICE_SKIP_RETURN_CODE})

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/CMakeLists.txt)
  add_subdirectory(bad_input)
endif()
