# gc2cl_review: the reviewer-facing outputs built on a translation's report (HTML review page,
# SARIF, annotated/coloured diff). Its own library so the engine does not grow a JSON-to-HTML layer.
file(GLOB review_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER review_sources EXCLUDE REGEX "_test\\.cc$")

add_library(gc2cl_review STATIC ${review_sources})
add_library(gc2cl::review ALIAS gc2cl_review)
# Headers are included as "review/x.h", like the engine's own areas.
target_include_directories(gc2cl_review PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gc2cl_review PUBLIC gc2cl_engine PRIVATE nlohmann_json::nlohmann_json)
if(COMMAND gc2cl_warnings)
  gc2cl_warnings(gc2cl_review)
endif()
