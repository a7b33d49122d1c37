target_sources(t2r_engine PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/learned/policy.cpp)
target_sources(t2r_engine PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/learned/learned_method.cpp)
