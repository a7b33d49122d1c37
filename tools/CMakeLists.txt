# The t2r command line: main.cpp plus one file per subcommand, each registering itself.
add_executable(t2r
  src/main.cpp
  src/flags.cpp
  src/output.cpp
  src/task_domain.cpp
  # What `t2r validate`, `t2r llm parse`, `t2r plan` and the Python module (python/) share once the files are read:
  # where a plan starts (--from-state, --prefix, --interferences), preparing a start, verifying a plan or a reply,
  # planning under limits, how a verdict is printed and the --json documents.
  src/start_state.cpp
  src/verdict_output.cpp
  src/plan_check.cpp
  src/plan_search.cpp
  src/read_watchdog.cpp
  src/motion_flags.cpp
  # The subcommands.
  src/cmd_validate.cpp
  src/cmd_plan.cpp
  src/cmd_domain.cpp
  src/domain_lint.cpp
  src/cmd_scene.cpp
  src/cmd_llm.cpp
  src/cmd_llm_bridge.cpp
  src/cmd_llm_serve.cpp
  src/cmd_learn.cpp
  src/bench_common.cpp
  src/cmd_bench.cpp
  src/interrupt.cpp
  src/cmd_report.cpp
  src/cmd_run.cpp
)
target_include_directories(t2r PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(t2r PRIVATE t2r::options t2r::bench fmt::fmt nlohmann_json::nlohmann_json)
