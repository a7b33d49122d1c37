# What `t2r validate`, `t2r llm parse`, `t2r plan` and the Python module (python/) share once the files are read:
# preparing a start, verifying a plan or a reply, planning under limits, and their JSON documents.
target_sources(t2r PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/plan_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/plan_search.cpp
  ${CMAKE_CURRENT_LIST_DIR}/src/read_watchdog.cpp
)
