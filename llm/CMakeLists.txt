# The LLM layer: the client (chat vocabulary, HTTP with retries, OpenAI and Ollama backends, reply cache, rate limits,
# configuration), the prompts, the oracle and mistakes backends, and the LLM planning methods.
t2r_folder_library(llm PUBLIC t2r::options t2r::domain t2r::translators t2r::engine
                   PRIVATE fmt::fmt nlohmann_json::nlohmann_json CURL::libcurl Threads::Threads)
target_sources(t2r_llm PRIVATE
  # The client layer.
  src/chat.cpp
  src/rate_limit.cpp
  src/http_client.cpp
  src/endpoint_common.cpp
  src/openai_backend.cpp
  src/ollama_backend.cpp
  src/cache.cpp
  src/backend_config.cpp
  # Prompt templates and builders: the Re-planning Prompt and its ablations, the Off-Planner, the prior methods.
  src/prompt_template.cpp
  src/prompt_context.cpp
  src/prompt_text.cpp
  src/replanning_prompt.cpp
  src/offline_prompt.cpp
  src/prior_methods.cpp
  # The offline backends: the oracle (reads only the prompt) and the seeded model of LLM mistakes over it.
  src/oracle_backend.cpp
  src/oracle_reading.cpp
  src/oracle_knowledge.cpp
  src/mistakes_backend.cpp
  # The methods, their table (planners.cpp) and the rules they share for reading replies.
  src/llm_method.cpp
  src/next_action.cpp
  src/program_run.cpp
  src/text2reaction.cpp
  src/tree_of_thought.cpp
  src/inner_monologue.cpp
  src/cape.cpp
  src/progprompt.cpp
  src/planners.cpp
  # The oracle served over loopback HTTP (`t2r llm serve-oracle`).
  src/loopback_http.cpp
  src/oracle_server.cpp
)
set_property(SOURCE src/prompt_template.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             T2R_DEFAULT_PROMPTS_DIR="${PROJECT_SOURCE_DIR}/tasks/prompts")
set_property(SOURCE src/oracle_knowledge.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             T2R_DEFAULT_TASKS_DIR="${PROJECT_SOURCE_DIR}/tasks")
