# The native domain and task languages: lexer, parser, printer, Constraint Statement renderer.
target_sources(t2r_translators PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/constraint_statement.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/literal_resolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/native_domain_parser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/native_lexer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/native_parser.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/native_printer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/native_resolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/native_task_parser.cpp
)
