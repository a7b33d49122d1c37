target_sources(t2r_translators PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/pddl_lexer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/pddl_action_resolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/pddl_domain_resolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/pddl_problem_resolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/pddl_read.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/pddl_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/plan_reader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/plan_steps.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/plan_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/plan_resolve.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/plan_writer.cpp
)
# The one JSON reader that keeps positions, shared by JSON plans, LLM replies and scenes.
target_sources(t2r_translators PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/json_source.cpp)
