# libFuzzer targets, one per reader; built only with -DT2R_FUZZ=ON and CXX=clang++-14 (docs/testing.md, "Fuzzing").
# They read shipped tasks from the source tree.
foreach(_name IN ITEMS native pddl plan scene reply state)
  add_executable(fuzz_${_name} fuzz_${_name}.cpp)
  target_link_libraries(fuzz_${_name} PRIVATE t2r::options t2r::translators)
  target_compile_definitions(fuzz_${_name} PRIVATE T2R_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
endforeach()
