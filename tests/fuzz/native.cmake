# libFuzzer target for the native domain and task languages (configure with -DT2R_FUZZ=ON and CXX=clang++-14).
add_executable(fuzz_native ${CMAKE_CURRENT_LIST_DIR}/fuzz_native.cpp)
target_link_libraries(fuzz_native PRIVATE t2r::options t2r::domain t2r::translators)
target_link_options(fuzz_native PRIVATE -fsanitize=fuzzer)
