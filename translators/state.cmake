# Reading a world state as a list of true atoms (t2r plan --from-state).
target_sources(t2r_translators PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/state_text.cpp)
