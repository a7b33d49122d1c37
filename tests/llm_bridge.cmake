# The LLM bridge: reply parser and verifier (reply corpus), prompts, oracle backend and the LLM methods.
t2r_add_tests(translators ${CMAKE_CURRENT_LIST_DIR}/unit/reply_parser_test.cpp)
t2r_add_tests(llm ${CMAKE_CURRENT_LIST_DIR}/unit/prompt_bridge_test.cpp ${CMAKE_CURRENT_LIST_DIR}/unit/prompt_demos_test.cpp)
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/llm_bridge_cli_test.cpp ${CMAKE_CURRENT_LIST_DIR}/cli/llm_methods_loopback_test.cpp
              ${CMAKE_CURRENT_LIST_DIR}/cli/oracle_text_only_test.cpp)
# The oracle served over loopback HTTP: the server in-process with a scripted backend, and `t2r llm serve-oracle`.
t2r_add_tests(llm ${CMAKE_CURRENT_LIST_DIR}/unit/llm_oracle_server_test.cpp)
# The seeded model of LLM mistakes over the oracle.
t2r_add_tests(llm ${CMAKE_CURRENT_LIST_DIR}/unit/mistakes_backend_test.cpp)
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/llm_serve_oracle_test.cpp)
