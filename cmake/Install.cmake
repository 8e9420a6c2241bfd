# install() rules and the exported CMake package, so that a user project can do
#   find_package(gc2cl REQUIRED)
#   gc2cl_translate(my_model EXPORT_DIR codegen/lib/my_model)
# Layout under the prefix:
#   bin/gc2cl                              the translator (imported target gc2cl::gc2cl)
#   share/bash-completion/completions/gc2cl, share/zsh/site-functions/_gc2cl, share/man/man1/gc2cl.1
#   share/gc2cl/rulesets/                  built-in rulesets and target profiles
#   include/gc2cl/                         opencl_helper.h and the MathWorks utility emulation
#   share/gc2cl/device/gc2cl_device.h      the OpenCL C side translated kernels include
#   lib/libgc2cl_runtime*.a                gc2cl::runtime (and its pure-C++ core)
#   lib/cmake/gc2cl/                       gc2clConfig.cmake, targets, gc2clTranslate.cmake
# Included from the top-level CMakeLists.txt after every component, since it names their targets;
# each part is installed only when its component is part of this build.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GC2CL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/gc2cl CACHE STRING
    "Where gc2clConfig.cmake is installed, relative to the prefix")
set(gc2cl_install_includedir ${CMAKE_INSTALL_INCLUDEDIR}/gc2cl)
set(gc2cl_install_datadir ${CMAKE_INSTALL_DATADIR}/gc2cl)

# Usage requirements that name source-tree folders cannot be exported as they are; give each an
# install-tree counterpart. (Components may write $<BUILD_INTERFACE:...> themselves, which this
# leaves alone.)
function(gc2cl_relocate_includes target install_dir)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT dirs)
    return()
  endif()
  set(relocated "")
  foreach(dir IN LISTS dirs)
    if(dir MATCHES "^\\$<")
      list(APPEND relocated "${dir}")
    else()
      list(APPEND relocated "$<BUILD_INTERFACE:${dir}>")
    endif()
  endforeach()
  list(APPEND relocated "$<INSTALL_INTERFACE:${install_dir}>")
  list(REMOVE_DUPLICATES relocated)
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${relocated}")
endfunction()

set(gc2cl_exported_targets "")
if(TARGET gc2cl)
  set_target_properties(gc2cl PROPERTIES EXPORT_NAME gc2cl)
  install(TARGETS gc2cl EXPORT gc2clTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  list(APPEND gc2cl_exported_targets gc2cl)
  # Its shell completions and man page (engine/CMakeLists.txt generates them), where bash-completion,
  # zsh and man look under the prefix.
  if(TARGET gc2cl_docs)
    install(FILES ${GC2CL_DOCS_DIR}/bash-completion/gc2cl
            DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
    install(FILES ${GC2CL_DOCS_DIR}/zsh/_gc2cl DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)
    install(FILES ${GC2CL_DOCS_DIR}/man/gc2cl.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/rulesets/ DESTINATION ${gc2cl_install_datadir}/rulesets
        FILES_MATCHING PATTERN "*.yaml" PATTERN "*.json" PATTERN "*.md")

if(TARGET gc2cl_runtime AND TARGET gc2cl_runtime_core)
  foreach(target gc2cl_runtime_core gc2cl_runtime)
    gc2cl_relocate_includes(${target} ${gc2cl_install_includedir})
  endforeach()
  set_target_properties(gc2cl_runtime PROPERTIES EXPORT_NAME runtime)
  set_target_properties(gc2cl_runtime_core PROPERTIES EXPORT_NAME runtime_core)
  install(TARGETS gc2cl_runtime_core gc2cl_runtime EXPORT gc2clTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/helper_runtime/include/ DESTINATION ${gc2cl_install_includedir}
          FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
  list(APPEND gc2cl_exported_targets gc2cl_runtime)
endif()
# The library emulations (helper_runtime/src/libs: gc2cl::blas, gc2cl::solver, gc2cl::fft, gc2cl::thrust and the
# bridge they share), each where its package was found; gc2clConfig.cmake finds their packages.
set(GC2CL_PACKAGE_LIBRARIES "")
if(TARGET gc2cl_runtime)
  foreach(lib library_bridge blas solver fft thrust)
    if(TARGET gc2cl_${lib})
      set_target_properties(gc2cl_${lib} PROPERTIES EXPORT_NAME ${lib})
      install(TARGETS gc2cl_${lib} EXPORT gc2clTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
      list(APPEND GC2CL_PACKAGE_LIBRARIES ${lib})
    endif()
  endforeach()
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/helper_runtime/device)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/helper_runtime/device/ DESTINATION ${gc2cl_install_datadir}/device
          FILES_MATCHING PATTERN "*.h")
endif()

if(gc2cl_exported_targets)
  install(EXPORT gc2clTargets NAMESPACE gc2cl:: DESTINATION ${GC2CL_INSTALL_CMAKEDIR})
endif()
configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/gc2clConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/gc2clConfig.cmake
  INSTALL_DESTINATION ${GC2CL_INSTALL_CMAKEDIR}
  PATH_VARS gc2cl_install_datadir gc2cl_install_includedir CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/gc2clConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gc2clConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/gc2clConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/gc2clTranslate.cmake
        DESTINATION ${GC2CL_INSTALL_CMAKEDIR})
