t2r_add_tests(engine ${CMAKE_CURRENT_LIST_DIR}/unit/learned_test.cpp)
