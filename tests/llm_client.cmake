# The LLM client layer against the loopback server tests/llm_server.py (started by the tests; never the network).
t2r_add_tests(llm
  ${CMAKE_CURRENT_LIST_DIR}/unit/llm_http_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/llm_openai_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/llm_ollama_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/llm_cache_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/llm_config_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/llm_rate_limit_test.cpp
)
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/llm_ping_test.cpp)
