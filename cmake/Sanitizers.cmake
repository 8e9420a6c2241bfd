# GC2CL_SANITIZE=address,undefined (any list -fsanitize accepts) instruments every target.
set(GC2CL_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
if(GC2CL_SANITIZE)
  add_compile_options(-fsanitize=${GC2CL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${GC2CL_SANITIZE})
endif()
