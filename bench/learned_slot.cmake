# The learned baseline defines make_learned_method (methods.hpp) in its own fragment bench/learned.cmake; until that
# exists, `learned` reports E267.
if(NOT EXISTS ${CMAKE_CURRENT_LIST_DIR}/learned.cmake)
  target_sources(t2r_bench PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/learned_unavailable.cpp)
endif()
