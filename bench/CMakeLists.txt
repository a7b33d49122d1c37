# The paper's benchmark harness: suites, the method registry, the runner with its journal, metrics and reports.
# (The micro-benchmarks of docs/performance.md are perf/.)
t2r_folder_library(bench PUBLIC t2r::options t2r::domain t2r::translators t2r::engine t2r::llm
                   PRIVATE fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
target_sources(t2r_bench PRIVATE
  src/suite.cpp
  src/methods.cpp
  # The LLM methods of the registry (text2reaction, its variants and ablations, the prior methods).
  src/llm_methods.cpp
  # The learned baseline of the registry: training from the optimal planner's episodes, loading a trained model.
  src/learned.cpp
  src/record.cpp
  src/metrics.cpp
  src/runner.cpp
  src/journal.cpp
  src/report.cpp
  src/charts.cpp
  src/compare.cpp
)
