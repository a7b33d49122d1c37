# libFuzzer targets, one *.cmake fragment per parser; built only with -DT2R_FUZZ=ON and CXX=clang++-14.
file(GLOB _fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT _fragments)
foreach(_f IN LISTS _fragments)
  include(${_f})
endforeach()
