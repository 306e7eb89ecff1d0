# The hostile-input suite: every loader and decoder against inputs built to break them (HostileInputs.h),
# in process with a counting allocator (its own executable: it replaces the global operator new), and the
# `eurosim` binary under CPU-time and memory checks. The network half is tests/net/HostileRobotTest.cpp.
add_executable(eurosim_hostile_tests
  AllocationCounter.cpp
  HostileLoadersTest.cpp
  HostileCliTest.cpp
)
target_link_libraries(eurosim_hostile_tests PRIVATE eurosim::core eurosim::workbench GTest::gtest_main)
target_compile_definitions(eurosim_hostile_tests PRIVATE
  EUROSIM_MAPS_DIR="${EUROSIM_MAPS_DIR}"
  EUROSIM_BINARY="$<TARGET_FILE:eurosim>")
if(EUROSIM_SANITIZE)
  target_compile_definitions(eurosim_hostile_tests PRIVATE EUROSIM_SANITIZED_BUILD=1)
endif()
add_dependencies(eurosim_hostile_tests eurosim)
eurosim_warnings(eurosim_hostile_tests)
gtest_discover_tests(eurosim_hostile_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
