target_sources(t2r_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/episode/executor.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/episode/interference.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/episode/method.cpp
)
