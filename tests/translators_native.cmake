t2r_add_tests(translators
  ${CMAKE_CURRENT_LIST_DIR}/unit/native_lexer_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/native_parser_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/native_task_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/native_printer_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/native_constraint_statement_test.cpp
)
