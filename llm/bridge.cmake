# The LLM bridge: prompt templates and builders (Re-planning Prompt, ablations, Off-Planner, prior methods), the
# oracle backend and the LLM planning methods; the oracle served over loopback HTTP (`t2r llm serve-oracle`).
target_sources(t2r_llm PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/prompt_template.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/prompt_context.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/prompt_text.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/replanning_prompt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/offline_prompt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/prior_methods.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/oracle_backend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/oracle_reading.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/oracle_knowledge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/mistakes_backend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/llm_method.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/next_action.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/program_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/text2reaction.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/tree_of_thought.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/inner_monologue.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/cape.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/progprompt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/planners.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/loopback_http.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/oracle_server.cpp
)
set_property(SOURCE ${CMAKE_CURRENT_LIST_DIR}/src/prompt_template.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             T2R_DEFAULT_PROMPTS_DIR="${PROJECT_SOURCE_DIR}/tasks/prompts")
set_property(SOURCE ${CMAKE_CURRENT_LIST_DIR}/src/oracle_knowledge.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             T2R_DEFAULT_TASKS_DIR="${PROJECT_SOURCE_DIR}/tasks")
