# One Catch2 executable per library, one for tests that read files with the translators to exercise the engine, and
# one for the end-to-end CLI tests. Each library's executable links that library (and so what it depends on) and
# nothing above it, so a test cannot lean on a layer its library does not have.
add_library(t2r_catch_main OBJECT main.cpp)
target_link_libraries(t2r_catch_main PUBLIC Catch2::Catch2)

# t2r_add_tests(<name> LINK <targets>... SOURCES <files>...): the executable t2r_<name>_tests and the ctest <name>.
function(t2r_add_tests name)
  cmake_parse_arguments(_t "" "" "LINK;SOURCES" ${ARGN})
  set(_exe t2r_${name}_tests)
  add_executable(${_exe} $<TARGET_OBJECTS:t2r_catch_main> ${_t_SOURCES})
  target_link_libraries(${_exe} PRIVATE Catch2::Catch2 t2r::options ${_t_LINK} fmt::fmt nlohmann_json::nlohmann_json
                        Threads::Threads)
  target_include_directories(${_exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${_exe} PRIVATE T2R_SOURCE_DIR="${PROJECT_SOURCE_DIR}" T2R_BINARY="$<TARGET_FILE:t2r>")
  add_dependencies(${_exe} t2r)
  add_test(NAME ${name} COMMAND ${_exe} --order rand --rng-seed 1)
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

t2r_add_tests(domain LINK t2r::domain SOURCES
  unit/atom_index_test.cpp
  unit/domain_builder_test.cpp
  unit/diagnostic_test.cpp
)

t2r_add_tests(translators LINK t2r::translators SOURCES
  # The native domain and task languages.
  unit/native_lexer_test.cpp
  unit/native_parser_test.cpp
  unit/native_task_test.cpp
  unit/native_printer_test.cpp
  unit/native_constraint_statement_test.cpp
  # PDDL, plans and the literal resolver they share.
  unit/pddl_reader_test.cpp
  unit/pddl_errors_test.cpp
  unit/pddl_roundtrip_test.cpp
  unit/plan_reader_test.cpp
  unit/literal_resolver_test.cpp
  # Scenes (motion feasibility's input) and their pictures.
  unit/motion_scene_test.cpp
  unit/scene_svg_test.cpp
)

t2r_add_tests(engine LINK t2r::engine SOURCES
  unit/grounding_test.cpp
  unit/validator_test.cpp
  unit/executor_test.cpp
  unit/learned_test.cpp
  # The STRIPS planner on models built in the tests.
  unit/landmark_store_test.cpp
  unit/search_generator_test.cpp
  unit/search_landmarks_test.cpp
  unit/search_limits_test.cpp
  unit/search_negative_pre_test.cpp
  unit/search_symmetry_test.cpp
)

# The engine on models the translators read from files (shipped tasks, fixtures written by the tests): grounding,
# search, verification and motion on real inputs, and the diagnostics every reader and the grounder emit.
t2r_add_tests(integration LINK t2r::translators t2r::engine SOURCES
  unit/diagnostic_codes_test.cpp
  unit/grounding_plan_only_test.cpp
  unit/motion_checker_test.cpp
  unit/pddl_adl_test.cpp
  unit/pddl_derived_test.cpp
  unit/pddl_cost_functions_test.cpp
  unit/plan_resolve_test.cpp
  unit/search_plan_fit_test.cpp
  unit/search_alternation_test.cpp
  unit/reply_parser_test.cpp
  unit/search_incremental_test.cpp
  unit/search_optimal_test.cpp
  unit/search_shorten_test.cpp
  unit/search_stubborn_test.cpp
)

t2r_add_tests(llm LINK t2r::llm SOURCES
  # The client layer against the loopback server tests/llm_server.py (started by the tests; never the network).
  unit/llm_http_test.cpp
  unit/llm_openai_test.cpp
  unit/llm_ollama_test.cpp
  unit/llm_cache_test.cpp
  unit/llm_config_test.cpp
  unit/llm_rate_limit_test.cpp
  # Prompts, the oracle, the methods; the oracle served over loopback HTTP; the seeded model of LLM mistakes.
  unit/prompt_bridge_test.cpp
  unit/prompt_demos_test.cpp
  unit/llm_oracle_server_test.cpp
  unit/mistakes_backend_test.cpp
)

t2r_add_tests(bench LINK t2r::bench SOURCES
  unit/bench_suite_test.cpp
  unit/bench_runner_test.cpp
  unit/bench_report_test.cpp
  unit/bench_charts_test.cpp
  unit/bench_learned_test.cpp
)

# The t2r command as a user runs it; a few compare its answers with the libraries' in-process ones.
t2r_add_tests(cli LINK t2r::llm SOURCES
  unit/native_domain_cli_test.cpp
  cli/plan_cli_test.cpp
  cli/walkplace_cli_test.cpp
  cli/plan_families_cli_test.cpp
  cli/kitchen_cli_test.cpp
  cli/scene_cli_test.cpp
  # One verifier, one verdict: `t2r validate`, `t2r llm parse`, engine::verify_plan and the LLM methods on the same
  # plans; the --json documents against docs/schemas/; a byte order mark is skipped by every reader alike; the bad
  # inputs of the hardening sweep through the commands (also run under the sanitizers).
  cli/validate_cli_test.cpp
  cli/same_verdict_test.cpp
  cli/json_schema_test.cpp
  cli/bom_cli_test.cpp
  cli/bad_input_sweep_test.cpp
  # The LLM bridge's commands, the methods over loopback HTTP, the oracle reading only the prompt's text,
  # `t2r llm serve-oracle` and `t2r llm ping`.
  cli/llm_bridge_cli_test.cpp
  cli/llm_methods_loopback_test.cpp
  cli/oracle_text_only_test.cpp
  cli/llm_serve_oracle_test.cpp
  cli/llm_ping_test.cpp
  # `t2r bench`, stopped by SIGINT/SIGTERM and resumed, damaged journal lines (W275).
  cli/bench_cli_test.cpp
  cli/bench_interrupt_test.cpp
  # The heuristics of docs/planner.md and the methods of docs/benchmark.md are those of the code's tables.
  cli/doc_lists_test.cpp
)

# Every diagnostic code the sources emit is documented in docs/error-codes.md.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME docs_error_codes COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-error-codes.py
                                       ${PROJECT_SOURCE_DIR})
# The `$ t2r ...` examples in README.md and docs/ print what the pages show.
add_test(NAME docs_examples COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-doc-examples.py
                                    ${PROJECT_SOURCE_DIR} $<TARGET_FILE:t2r>)
