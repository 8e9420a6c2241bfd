# Fuzzing (docs/reliability.md). Each fuzz target is one fuzz_<name>.cc defining
# LLVMFuzzerTestOneInput, built two ways:
#  - always: fuzz_replay_<name>, the target linked with replay_main.cc using the normal compiler;
#    CTest replays tests/fuzz/regressions/<name>/ (every finding ever made), the hand-written
#    hostile seeds and the repository's own inputs through it;
#  - with -DGC2CL_BUILD_FUZZERS=ON and clang: fuzz_<name>, a libFuzzer binary
#    (-fsanitize=fuzzer plus GC2CL_SANITIZE), run by tools/run-fuzzers.
# A target is built only once the engine sources it exercises exist.
set(fuzz_root ${PROJECT_SOURCE_DIR})

set(fuzz_targets "")
if(EXISTS ${fuzz_root}/engine/source_text.cc AND EXISTS ${fuzz_root}/engine/structure.cc)
  list(APPEND fuzz_targets scan)
endif()
if(EXISTS ${fuzz_root}/engine/rules/rule_yaml.cc)
  list(APPEND fuzz_targets rule_load)
endif()
if(EXISTS ${fuzz_root}/engine/rules/apply.cc AND EXISTS ${fuzz_root}/engine/translate/cuda_split.cc)
  list(APPEND fuzz_targets rule_apply)
endif()

# What each target's inputs look like, for the replay's file filter and the seed corpus.
set(fuzz_exts_scan ".cu;.cuh;.h;.hpp;.c;.cpp;.cl")
set(fuzz_exts_rule_load ".yaml")
set(fuzz_exts_rule_apply ".cu;.cuh;.h;.hpp;.c;.cpp")
# The repository's own inputs that are replayed and seed the fuzzers (read in place, not copied
# into the source tree twice).
set(fuzz_repo_inputs_scan ${fuzz_root}/tests/golden ${fuzz_root}/frenet_case/gpucoder_export)
set(fuzz_repo_inputs_rule_load ${fuzz_root}/rulesets)
set(fuzz_repo_inputs_rule_apply ${fuzz_root}/tests/golden ${fuzz_root}/frenet_case/gpucoder_export)

set(fuzz_clang OFF)
if(GC2CL_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(fuzz_clang ON)
elseif(GC2CL_BUILD_FUZZERS)
  message(WARNING "GC2CL_BUILD_FUZZERS needs clang (CXX is ${CMAKE_CXX_COMPILER_ID}): "
                  "only the replay drivers are built")
endif()

foreach(name IN LISTS fuzz_targets)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cc)
    continue()
  endif()
  # Replay driver: always built, normal compiler, part of the normal CTest suite.
  add_executable(fuzz_replay_${name} fuzz_${name}.cc replay_main.cc)
  target_link_libraries(fuzz_replay_${name} PRIVATE gc2cl_engine)
  target_compile_definitions(fuzz_replay_${name} PRIVATE
    GC2CL_SOURCE_ROOT="${PROJECT_SOURCE_DIR}" GC2CL_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gc2cl_warnings(fuzz_replay_${name})

  set(replay_paths ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  add_test(NAME fuzz_replay:${name}:regressions
           COMMAND fuzz_replay_${name} ${replay_paths})
  set(repo_paths "")
  foreach(dir IN LISTS fuzz_repo_inputs_${name})
    if(IS_DIRECTORY ${dir})
      list(APPEND repo_paths ${dir})
    endif()
  endforeach()
  if(repo_paths)
    list(JOIN fuzz_exts_${name} "," ext_list)
    add_test(NAME fuzz_replay:${name}:repo_inputs
             COMMAND fuzz_replay_${name} --ext ${ext_list} ${repo_paths})
  endif()
  set_tests_properties(fuzz_replay:${name}:regressions PROPERTIES LABELS "fuzz;unit")

  if(fuzz_clang)
    add_executable(fuzz_${name} fuzz_${name}.cc)
    target_link_libraries(fuzz_${name} PRIVATE gc2cl_engine)
    target_compile_definitions(fuzz_${name} PRIVATE
      GC2CL_SOURCE_ROOT="${PROJECT_SOURCE_DIR}" GC2CL_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)

    # Seed corpus, assembled at configure time in the build folder: hand-written hostile seeds plus
    # copies of the repository inputs (flattened names, so nothing collides).
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    file(REMOVE_RECURSE ${corpus})
    file(MAKE_DIRECTORY ${corpus})
    set(globs "")
    foreach(dir IN LISTS fuzz_repo_inputs_${name})
      foreach(ext IN LISTS fuzz_exts_${name})
        list(APPEND globs ${dir}/*${ext})
      endforeach()
    endforeach()
    file(GLOB_RECURSE seed_files CONFIGURE_DEPENDS ${globs}
         ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}/*
         ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
    foreach(seed IN LISTS seed_files)
      file(RELATIVE_PATH rel ${fuzz_root} ${seed})
      string(REGEX REPLACE "[^A-Za-z0-9._-]" "_" flat "${rel}")
      configure_file(${seed} ${corpus}/${flat} COPYONLY)
    endforeach()
  endif()
endforeach()
