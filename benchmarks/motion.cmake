t2r_add_benchmark(motion_bench ${CMAKE_CURRENT_LIST_DIR}/motion_bench.cpp)
