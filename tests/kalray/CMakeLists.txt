# The Kalray MPPA build files gc2cl writes for the kalray-mppa-coolidge2 target, checked with a
# dry run of make (the kvx toolchain cannot run here).
if(TARGET gc2cl)
  add_test(NAME kalray:make-dry-run
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kalray_make_test.sh $<TARGET_FILE:gc2cl>
                   ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/frenet_case/gpucoder_export)
  set_tests_properties(kalray:make-dry-run PROPERTIES SKIP_RETURN_CODE ${GC2CL_SKIP_RETURN_CODE}
                                                      LABELS "kalray")
endif()
