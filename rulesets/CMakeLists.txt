# Rule examples under CTest: `gc2cl rules test` runs every rule's examples and untouched inputs
# through that rule alone; it fails when any fails and when zero examples ran (proved by the
# no-examples test on a ruleset without examples: exit 2 with GC2CL-E044).
if(NOT TARGET gc2cl)
  return()
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder/ruleset.yaml)
  add_test(NAME rules:gpucoder:examples
           COMMAND gc2cl rules test --ruleset ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder)
  add_test(NAME rules:gpucoder:lint
           COMMAND gc2cl rules lint --ruleset ${CMAKE_CURRENT_SOURCE_DIR}/gpucoder)
  # The built-in ruleset is found without --ruleset from any working directory.
  add_test(NAME rules:gpucoder:builtin-found
           COMMAND gc2cl rules lint WORKING_DIRECTORY /)
  set_tests_properties(rules:gpucoder:builtin-found PROPERTIES
                       PASS_REGULAR_EXPRESSION "gpucoder: [0-9]+ rules")
endif()

set(engine_testdata ${PROJECT_SOURCE_DIR}/engine/rules/testdata)
add_test(NAME rules:fixture:examples
         COMMAND gc2cl rules test --ruleset ${engine_testdata}/mini)
# Fails for the right reason: exit 2 with E044, not any failure.
add_test(NAME rules:no-examples-fails
         COMMAND sh -c "\"$0\" rules test --ruleset \"$1\" 2>&1; echo exit=$?"
                 $<TARGET_FILE:gc2cl> ${engine_testdata}/no-examples)
set_tests_properties(rules:no-examples-fails PROPERTIES PASS_REGULAR_EXPRESSION
                     "error\\[GC2CL-E044\\]: no rule examples ran.*exit=2")

# The CPU reference ruleset of `gc2cl verify`.
add_test(NAME rules:cuda-cpu-reference:examples
         COMMAND gc2cl rules test --ruleset ${CMAKE_CURRENT_SOURCE_DIR}/cuda-cpu-reference)
add_test(NAME rules:cuda-cpu-reference:lint
         COMMAND gc2cl rules lint --ruleset ${CMAKE_CURRENT_SOURCE_DIR}/cuda-cpu-reference)
