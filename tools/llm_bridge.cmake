# `t2r llm prompt|answer|parse`: the LLM bridge's subcommands (prompts, oracle or model answers, reply parsing).
target_sources(t2r PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/cmd_llm_bridge.cpp)
# `t2r llm serve-oracle`: the oracle backend served over loopback HTTP (OpenAI and Ollama APIs).
target_sources(t2r PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/cmd_llm_serve.cpp)
