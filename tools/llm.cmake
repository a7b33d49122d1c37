# `t2r llm` and its subcommand registry; `t2r llm ping`.
target_sources(t2r PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/cmd_llm.cpp)
