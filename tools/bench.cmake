target_sources(t2r PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/bench_common.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/cmd_bench.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/interrupt.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/cmd_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/cmd_run.cpp
)
target_link_libraries(t2r PRIVATE t2r::bench)
