t2r_add_tests(engine
  ${CMAKE_CURRENT_LIST_DIR}/unit/search_generator_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/search_landmarks_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/search_limits_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/search_optimal_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/search_shorten_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/search_symmetry_test.cpp
)
