# Benchmarks of the learning layer (figures go to docs/learning.md, "Benchmark").
if(benchmark_FOUND)
  add_executable(fuzzball-bench-learning learning_bench.cpp)
  target_link_libraries(fuzzball-bench-learning PRIVATE fuzzball_learning benchmark::benchmark)
endif()
