target_sources(t2r_bench PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/suite.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/methods.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/record.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/runner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/journal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/charts.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/compare.cpp
)
