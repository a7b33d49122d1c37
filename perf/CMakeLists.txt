# The micro-benchmarks behind docs/performance.md (Google Benchmark and timing programs; the Python scripts beside
# them time whole `t2r` commands). Built with T2R_BENCHMARKS=ON (default). The paper's benchmark is bench/ and
# `t2r bench`.
find_package(benchmark REQUIRED)

# t2r_add_perf(<name> <libraries>...): perf/<name>.cpp linked with the libraries it measures.
function(t2r_add_perf name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE benchmark::benchmark t2r::options ${ARGN} fmt::fmt
                        nlohmann_json::nlohmann_json Threads::Threads)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE T2R_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

t2r_add_perf(validate_bench t2r::engine)                     # validating plans
t2r_add_perf(planner_bench t2r::translators t2r::engine)     # the STRIPS planner on every tasks/pddl family
t2r_add_perf(heuristic_bench t2r::translators t2r::engine)   # one heuristic evaluation
t2r_add_perf(motion_bench t2r::translators t2r::engine)      # motion feasibility checks
t2r_add_perf(bridge_bench t2r::llm)                          # prompts, reply parsing and verification
t2r_add_perf(llm_client_bench t2r::llm)                      # the HTTP client against the loopback test server
