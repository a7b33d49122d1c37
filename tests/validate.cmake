t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/validate_cli_test.cpp)
# One verifier, one verdict: `t2r validate`, `t2r llm parse`, engine::verify_plan and the LLM methods on the same plans.
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/same_verdict_test.cpp)
# The --json documents of validate, plan and llm parse against docs/schemas/.
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/json_schema_test.cpp)
# A byte order mark is skipped by every reader alike; `t2r run` reports a broken task against the task file.
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/bom_cli_test.cpp)
# The bad inputs of the hardening sweep through the commands (also run under the sanitizers).
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/bad_input_sweep_test.cpp)
