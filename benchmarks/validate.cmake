t2r_add_benchmark(validate_bench ${CMAKE_CURRENT_LIST_DIR}/validate_bench.cpp)
