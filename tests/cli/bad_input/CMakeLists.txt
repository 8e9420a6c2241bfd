# Bad-input suite (docs/reliability.md): one CTest test per case folder under cases/, each run by
# run_case.sh against the built gc2cl, plus the determinism test. Added from tests/cli/.
if(NOT TARGET gc2cl)
  message(STATUS "bad_input: no gc2cl target yet, suite not added")
  return()
endif()

file(GLOB case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*/case.txt)
list(SORT case_files)
foreach(case_file IN LISTS case_files)
  get_filename_component(case_dir ${case_file} DIRECTORY)
  get_filename_component(case_name ${case_dir} NAME)
  add_test(NAME bad_input:${case_name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh --gc2cl $<TARGET_FILE:gc2cl>
                   ${case_dir})
  set_tests_properties(bad_input:${case_name} PROPERTIES LABELS "cli;bad_input" TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endforeach()

add_test(NAME bad_input:determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism.sh --gc2cl $<TARGET_FILE:gc2cl>
                 --source-root ${PROJECT_SOURCE_DIR})
set_tests_properties(bad_input:determinism PROPERTIES LABELS "cli;bad_input" TIMEOUT 600)
