t2r_add_tests(domain
  ${CMAKE_CURRENT_LIST_DIR}/unit/domain_builder_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/diagnostic_test.cpp
)
t2r_add_tests(engine
  ${CMAKE_CURRENT_LIST_DIR}/unit/grounding_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/grounding_plan_only_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/validator_test.cpp
)
t2r_add_tests(engine ${CMAKE_CURRENT_LIST_DIR}/unit/executor_test.cpp)
