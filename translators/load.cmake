target_sources(t2r_translators PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/load.cpp)
