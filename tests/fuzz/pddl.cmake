# libFuzzer targets for the PDDL domain/problem reader and the plan reader (configure with -DT2R_FUZZ=ON and
# CXX=clang++-14).
add_executable(fuzz_pddl ${CMAKE_CURRENT_LIST_DIR}/fuzz_pddl.cpp)
target_link_libraries(fuzz_pddl PRIVATE t2r::options t2r::domain t2r::translators)
target_link_options(fuzz_pddl PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_plan ${CMAKE_CURRENT_LIST_DIR}/fuzz_plan.cpp)
target_link_libraries(fuzz_plan PRIVATE t2r::options t2r::domain t2r::translators)
target_link_options(fuzz_plan PRIVATE -fsanitize=fuzzer)
