t2r_add_benchmark(planner_bench ${CMAKE_CURRENT_LIST_DIR}/planner_bench.cpp)
