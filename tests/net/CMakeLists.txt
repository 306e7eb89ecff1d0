# Tests of the ZeroMQ transport (eurosim::net) and the robot/live commands, on loopback only. Every socket
# binds port * (the OS picks a free one), so the tests run in parallel without clashes.
add_executable(eurosim_net_tests
  EmulatedMotorsTest.cpp
  EndpointAndKeysTest.cpp
  TelemetryLinkTest.cpp
  HostilePublisherTest.cpp
  HostileRobotTest.cpp
  CommandLinkTest.cpp
  RobotProcessTest.cpp
  RemoteMotorsTest.cpp
  TeleopProcessTest.cpp
  TeleopLinkTest.cpp
  SimTelemetryProcessTest.cpp
)
target_link_libraries(eurosim_net_tests PRIVATE eurosim::net eurosim::workbench GTest::gtest_main)
target_compile_definitions(eurosim_net_tests PRIVATE
  EUROSIM_MAPS_DIR="${EUROSIM_MAPS_DIR}"
  EUROSIM_BINARY="$<TARGET_FILE:eurosim>"
  EUROSIM_DEFAULT_POLICY="${EUROSIM_ASSETS_DIR}/policies/default.json")
add_dependencies(eurosim_net_tests eurosim)
eurosim_warnings(eurosim_net_tests)
gtest_discover_tests(eurosim_net_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
