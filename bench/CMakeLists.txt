# The benchmark harness: suites, the method registry, the runner, metrics and reports. Sources are listed in the
# *.cmake fragments of this folder, one per component.
add_library(t2r_bench STATIC)
add_library(t2r::bench ALIAS t2r_bench)
target_include_directories(t2r_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(t2r_bench PUBLIC t2r::options t2r::domain t2r::translators t2r::engine t2r::llm
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
file(GLOB _fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT _fragments)
foreach(_f IN LISTS _fragments)
  include(${_f})
endforeach()
get_target_property(_srcs t2r_bench SOURCES)
if(NOT _srcs)
  target_sources(t2r_bench PRIVATE ${PROJECT_SOURCE_DIR}/cmake/empty.cpp)
endif()
