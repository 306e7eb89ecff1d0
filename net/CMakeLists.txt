# eurosim::net — ZeroMQ transport of the telemetry and command protocols (core/telemetry holds the pure codec).
# The only EuroSim library that links libzmq; core/ stays free of it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZMQ REQUIRED IMPORTED_TARGET libzmq>=4.3)
add_library(eurosim_net
  Endpoint.cpp
  TelemetryPublisher.cpp
  TelemetrySubscriber.cpp
  CurveKeys.cpp
  CommandServer.cpp
  CommandClient.cpp
  EmulatedMotors.cpp
  RobotEmulator.cpp
  LiveSource.cpp
  CommandLinkThread.cpp
  RemoteMotors.cpp
)
add_library(eurosim::net ALIAS eurosim_net)
target_include_directories(eurosim_net PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eurosim_net PUBLIC eurosim::core PkgConfig::ZMQ)
eurosim_warnings(eurosim_net)
