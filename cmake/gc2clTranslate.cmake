# gc2cl_translate(<target> EXPORT_DIR <dir> [TARGET_PROFILE <profile>] [EXTRA_RULES <dir>...]
#                 [OUTPUT_DIR <dir>] [INCLUDE_EXAMPLES])
#   Translates a GPU Coder export at build time (re-run whenever a file of the export changes) and
#   builds the translated host code into the static library <target>, linking gc2cl::runtime.
#   The export's examples/ folder (a sample main) is left out unless INCLUDE_EXAMPLES is given.
#   The kernels (.cl) and gc2cl_device.h are copied into one folder, the target's GC2CL_KERNEL_DIR
#   property; consumers get it as the compile definition GC2CL_KERNEL_DIR="<dir>" too.
# gc2cl_copy_kernels(<executable> <translated target>)
#   Copies those kernel files beside <executable> after each link, where the runtime finds them
#   without any environment variable (search order: docs/contracts.md).
# Works with an installed package (find_package(gc2cl)) and inside the gc2cl build tree.

# Script mode: `cmake -DGC2CL_FROM=<out-dir> -DGC2CL_TO=<kernel-dir> -DGC2CL_DEVICE_HEADER=<h> -P`
# copies every .cl of the out-dir (keeping sub-folders) and the device header.
if(CMAKE_SCRIPT_MODE_FILE AND DEFINED GC2CL_FROM)
  file(GLOB_RECURSE kernels RELATIVE "${GC2CL_FROM}" "${GC2CL_FROM}/*.cl")
  file(MAKE_DIRECTORY "${GC2CL_TO}")
  foreach(kernel IN LISTS kernels)
    get_filename_component(sub "${kernel}" DIRECTORY)
    file(COPY "${GC2CL_FROM}/${kernel}" DESTINATION "${GC2CL_TO}/${sub}")
  endforeach()
  if(GC2CL_DEVICE_HEADER)
    file(COPY "${GC2CL_DEVICE_HEADER}" DESTINATION "${GC2CL_TO}")
  endif()
  file(WRITE "${GC2CL_TO}/gc2cl-kernels.stamp" "${kernels}\n")
  return()
endif()

set(GC2CL_TRANSLATE_SCRIPT "${CMAKE_CURRENT_LIST_FILE}" CACHE INTERNAL "gc2clTranslate.cmake")

function(gc2cl_translate target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "INCLUDE_EXAMPLES" "EXPORT_DIR;TARGET_PROFILE;OUTPUT_DIR"
                        "EXTRA_RULES")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "gc2cl_translate(${target}): unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_EXPORT_DIR)
    message(FATAL_ERROR "gc2cl_translate(${target}): EXPORT_DIR is required")
  endif()
  if(TARGET gc2cl::gc2cl)
    set(tool gc2cl::gc2cl)
  elseif(TARGET gc2cl)
    set(tool gc2cl)         # inside the gc2cl build tree
  else()
    message(FATAL_ERROR "gc2cl_translate(${target}): no gc2cl executable target; "
                        "find_package(gc2cl) first")
  endif()
  if(TARGET gc2cl::runtime)
    set(runtime gc2cl::runtime)
  else()
    message(FATAL_ERROR "gc2cl_translate(${target}): gc2cl::runtime is not available")
  endif()
  if(NOT GC2CL_DEVICE_INCLUDE_DIR OR NOT EXISTS "${GC2CL_DEVICE_INCLUDE_DIR}/gc2cl_device.h")
    message(FATAL_ERROR "gc2cl_translate(${target}): gc2cl_device.h not found "
                        "(GC2CL_DEVICE_INCLUDE_DIR='${GC2CL_DEVICE_INCLUDE_DIR}')")
  endif()

  get_filename_component(export_dir "${arg_EXPORT_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT IS_DIRECTORY "${export_dir}")
    message(FATAL_ERROR "gc2cl_translate(${target}): EXPORT_DIR '${export_dir}' is not a folder")
  endif()
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}.gc2cl")
  if(arg_OUTPUT_DIR)
    get_filename_component(out_dir "${arg_OUTPUT_DIR}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  set(kernel_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}.kernels")

  # Output names are known from the export at configure time: X.cu -> X.cpp (+ X.cl, found after
  # the run), X.c / X.cpp copied unchanged. CONFIGURE_DEPENDS re-globs when files come and go.
  file(GLOB_RECURSE inputs RELATIVE "${export_dir}" CONFIGURE_DEPENDS "${export_dir}/*")
  list(SORT inputs)
  set(depends "")
  set(sources "")
  foreach(rel IN LISTS inputs)
    list(APPEND depends "${export_dir}/${rel}")
    if(rel MATCHES "^examples/" AND NOT arg_INCLUDE_EXAMPLES)
      continue()
    endif()
    if(rel MATCHES "\\.cu$")
      string(REGEX REPLACE "\\.cu$" ".cpp" cpp "${rel}")
      list(APPEND sources "${out_dir}/${cpp}")
    elseif(rel MATCHES "\\.(c|cpp|cc|cxx)$")
      list(APPEND sources "${out_dir}/${rel}")
    endif()
  endforeach()
  if(NOT sources)
    message(FATAL_ERROR "gc2cl_translate(${target}): no .cu or C/C++ sources in '${export_dir}'")
  endif()

  set(options "")
  if(arg_TARGET_PROFILE)
    list(APPEND options --target "${arg_TARGET_PROFILE}")
  endif()
  foreach(dir IN LISTS arg_EXTRA_RULES)
    get_filename_component(dir "${dir}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND options --extra-rules "${dir}")
    file(GLOB_RECURSE rule_files CONFIGURE_DEPENDS "${dir}/*.yaml")
    list(APPEND depends ${rule_files})
  endforeach()

  add_custom_command(
    OUTPUT ${sources} "${out_dir}/gc2cl-report.json" "${kernel_dir}/gc2cl-kernels.stamp"
    COMMAND ${tool} translate "${export_dir}" -o "${out_dir}" ${options}
    # gc2cl may leave an unchanged file untouched; the build must still see its outputs as new.
    COMMAND ${CMAKE_COMMAND} -E touch ${sources}
    COMMAND ${CMAKE_COMMAND} "-DGC2CL_FROM=${out_dir}" "-DGC2CL_TO=${kernel_dir}"
            "-DGC2CL_DEVICE_HEADER=${GC2CL_DEVICE_INCLUDE_DIR}/gc2cl_device.h"
            -P "${GC2CL_TRANSLATE_SCRIPT}"
    DEPENDS ${depends} ${tool} "${GC2CL_TRANSLATE_SCRIPT}"
    COMMENT "gc2cl: translating ${arg_EXPORT_DIR} for ${target}"
    VERBATIM)

  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC "${out_dir}")
  target_link_libraries(${target} PUBLIC ${runtime})
  target_compile_definitions(${target} PUBLIC "GC2CL_KERNEL_DIR=\"${kernel_dir}\"")
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES GC2CL_KERNEL_DIR "${kernel_dir}"
                                             GC2CL_OUTPUT_DIR "${out_dir}")
endfunction()

function(gc2cl_copy_kernels executable translated)
  get_target_property(kernel_dir ${translated} GC2CL_KERNEL_DIR)
  if(NOT kernel_dir)
    message(FATAL_ERROR "gc2cl_copy_kernels: '${translated}' was not made by gc2cl_translate()")
  endif()
  add_custom_command(TARGET ${executable} POST_BUILD
    COMMAND ${CMAKE_COMMAND} "-DGC2CL_FROM=${kernel_dir}" "-DGC2CL_TO=$<TARGET_FILE_DIR:${executable}>"
            "-DGC2CL_DEVICE_HEADER=${kernel_dir}/gc2cl_device.h" -P "${GC2CL_TRANSLATE_SCRIPT}"
    VERBATIM)
endfunction()
