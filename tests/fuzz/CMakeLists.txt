# The fuzz targets of every input boundary (FuzzTargets.h). The checks build in every configuration: the
# regular test suite replays tests/fuzz/corpus and tests/fuzz/regressions through them. With
# -DEUROSIM_FUZZ=ON (clang only) each also becomes a libFuzzer executable fuzz_NAME.
add_library(eurosim_fuzz_targets STATIC FuzzTargets.cpp)
target_link_libraries(eurosim_fuzz_targets PUBLIC eurosim::core)
target_compile_definitions(eurosim_fuzz_targets PRIVATE
  EUROSIM_FUZZ_STATE_MAP="${CMAKE_SOURCE_DIR}/maps/thesis/small_1.json")
eurosim_warnings(eurosim_fuzz_targets)

if(EUROSIM_FUZZ)
  set(index 0)
  foreach(name map policy recording telemetry command job state)
    add_executable(fuzz_${name} FuzzMain.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE EUROSIM_FUZZ_TARGET=${index})
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE eurosim_fuzz_targets)
    eurosim_warnings(fuzz_${name})
    math(EXPR index "${index} + 1")
  endforeach()
endif()
