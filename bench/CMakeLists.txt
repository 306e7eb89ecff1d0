find_package(benchmark REQUIRED)

add_executable(eurosim_bench
  MapBench.cpp
  LearnBench.cpp
  PlanBench.cpp
  MatchBench.cpp
  NavBench.cpp
)
target_link_libraries(eurosim_bench PRIVATE eurosim::core benchmark::benchmark_main)
target_compile_definitions(eurosim_bench PRIVATE EUROSIM_MAPS_DIR="${EUROSIM_MAPS_DIR}")
eurosim_warnings(eurosim_bench)
