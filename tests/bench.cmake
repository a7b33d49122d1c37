t2r_add_tests(bench
  ${CMAKE_CURRENT_LIST_DIR}/unit/bench_suite_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/bench_runner_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/bench_report_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/bench_charts_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/unit/bench_learned_test.cpp
)
target_link_libraries(t2r_bench_tests PRIVATE t2r::bench)
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/bench_cli_test.cpp)
# `t2r bench` stopped by SIGINT/SIGTERM and resumed; damaged journal lines (W275).
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/bench_interrupt_test.cpp)
