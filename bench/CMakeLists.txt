find_package(benchmark REQUIRED)

add_executable(eurosim_bench
  MapBench.cpp
  LearnBench.cpp
  PlanBench.cpp
  MatchBench.cpp
  FieldBench.cpp
  NavBench.cpp
  TelemetryBench.cpp
  HostileBench.cpp
  ChartBench.cpp
)
target_link_libraries(eurosim_bench PRIVATE eurosim::core benchmark::benchmark_main)
target_compile_definitions(eurosim_bench PRIVATE EUROSIM_MAPS_DIR="${EUROSIM_MAPS_DIR}" EUROSIM_ASSETS_DIR="${EUROSIM_ASSETS_DIR}")
eurosim_warnings(eurosim_bench)

# The ZeroMQ transport's latency against bare ZeroMQ (a separate program: eurosim_bench links no libzmq).
add_executable(eurosim_net_bench NetBench.cpp)
target_link_libraries(eurosim_net_bench PRIVATE eurosim::net benchmark::benchmark_main)
eurosim_warnings(eurosim_net_bench)
