# The LLM client layer: chat vocabulary, HTTP client with retries, OpenAI and Ollama backends, reply cache,
# rate limits and the flag/environment configuration.
target_sources(t2r_llm PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/chat.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/rate_limit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/http_client.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/endpoint_common.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/openai_backend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/ollama_backend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/cache.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/backend_config.cpp
)
