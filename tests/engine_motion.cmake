# Motion feasibility and scenes (issue 4).
t2r_add_tests(engine ${CMAKE_CURRENT_LIST_DIR}/unit/motion_checker_test.cpp)
t2r_add_tests(translators ${CMAKE_CURRENT_LIST_DIR}/unit/motion_scene_test.cpp ${CMAKE_CURRENT_LIST_DIR}/unit/scene_svg_test.cpp)
t2r_add_tests(cli ${CMAKE_CURRENT_LIST_DIR}/cli/scene_cli_test.cpp)
