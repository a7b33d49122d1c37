# `t2r scene check|render` (issue 4).
target_sources(t2r PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/cmd_scene.cpp)
