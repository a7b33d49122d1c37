t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/validate_cli_test.cpp)
