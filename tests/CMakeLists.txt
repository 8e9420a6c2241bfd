# Cross-component suites; each folder here with a CMakeLists.txt is one suite (golden, cli, fuzz...).
file(GLOB suite_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT suite_dirs)
foreach(dir IN LISTS suite_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
