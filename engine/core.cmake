target_sources(t2r_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/grounded_task.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/grounding.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/state.cpp
)
target_sources(t2r_engine PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/validator.cpp)
