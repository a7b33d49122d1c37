target_sources(t2r PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/cmd_validate.cpp)
target_sources(t2r PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/motion_flags.cpp)
