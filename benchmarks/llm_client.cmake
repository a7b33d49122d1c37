t2r_add_benchmark(llm_client_bench ${CMAKE_CURRENT_LIST_DIR}/llm_client_bench.cpp)
