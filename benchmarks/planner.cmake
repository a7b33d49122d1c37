t2r_add_benchmark(planner_bench ${CMAKE_CURRENT_LIST_DIR}/planner_bench.cpp)
t2r_add_benchmark(heuristic_bench ${CMAKE_CURRENT_LIST_DIR}/heuristic_bench.cpp)
