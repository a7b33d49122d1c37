t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/plan_cli_test.cpp)
