add_library(t2r_engine
  src/grounded_task.cpp
  src/grounding.cpp
  src/state.cpp
)
add_library(t2r::engine ALIAS t2r_engine)
target_include_directories(t2r_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(t2r_engine PUBLIC t2r::domain PRIVATE fmt::fmt)
