# Plan verification before execution (the verdict for `t2r validate`, `t2r llm parse` and LLM repair rounds).
target_sources(t2r_engine PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/plan_verifier.cpp
)
