target_sources(t2r PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/flags.cpp)
target_sources(t2r PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/output.cpp)
target_sources(t2r PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/task_domain.cpp)
