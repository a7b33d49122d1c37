# What `t2r plan`, `t2r validate` and `t2r llm parse` share: where a plan starts (--from-state, --prefix,
# --interferences), how a verdict is printed, and the JSON answers of --json.
target_sources(t2r PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/start_state.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/verdict_output.cpp
)
