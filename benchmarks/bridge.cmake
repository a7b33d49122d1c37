t2r_add_benchmark(bridge_bench ${CMAKE_CURRENT_LIST_DIR}/bridge_bench.cpp)
