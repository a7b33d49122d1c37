t2r_add_tests(translators
  ${CMAKE_CURRENT_LIST_DIR}/unit/pddl_reader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/pddl_errors_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/pddl_roundtrip_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/pddl_cost_functions_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/plan_reader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/plan_resolve_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/literal_resolver_test.cpp
)
t2r_add_tests(translators ${CMAKE_CURRENT_LIST_DIR}/unit/diagnostic_codes_test.cpp)
