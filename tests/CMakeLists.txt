find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(fuzz)

# Unit and integration tests of the engine and the CLI; they need no GUI package.
add_executable(eurosim_tests
  core/GeometryTest.cpp
  core/MapFileTest.cpp
  core/BadMapsTest.cpp
  core/MirrorTest.cpp
  core/TeamFrameTest.cpp
  core/ScoringTest.cpp
  core/AtomicFileTest.cpp
  core/InputPolicyTest.cpp
  core/ReachabilityTest.cpp
  core/GridEnvTest.cpp
  core/GridSolverTest.cpp
  core/FeaturesTest.cpp
  core/SarsaTest.cpp
  core/StableLearningTest.cpp
  core/PolicyFileTest.cpp
  core/HashTest.cpp
  core/TrainingTest.cpp
  core/TeleopTest.cpp
  core/SignalsTest.cpp
  core/IncludeGraphTest.cpp
  core/ChartModelTest.cpp
  core/PlannerTest.cpp
  core/FieldPlannerTest.cpp
  core/FieldActionsTest.cpp
  core/FieldSolverTest.cpp
  core/FieldPolicyTest.cpp
  core/NavMeshTest.cpp
  core/MotionTest.cpp
  core/MatchTest.cpp
  workbench/MapEditorTest.cpp
  workbench/TrainingJobTest.cpp
  workbench/MatchSessionTest.cpp
  workbench/BoardDrawingTest.cpp
  workbench/WorkbenchModelTest.cpp
  workbench/ScriptCommandsTest.cpp
  workbench/SettingsTest.cpp
  workbench/LiveViewTest.cpp
  workbench/TeleopSessionTest.cpp
  core/TelemetryTest.cpp
  core/ExperimentTest.cpp
  cli/CliTest.cpp
  cli/FieldCliTest.cpp
  cli/ExperimentCliTest.cpp
  cli/TrainCliTest.cpp
  fuzz/FuzzCorpusTest.cpp
)
target_link_libraries(eurosim_tests PRIVATE eurosim::core eurosim::workbench eurosim_fuzz_targets GTest::gtest_main)
# Test data is found through compile definitions, never through paths relative to the working directory.
target_compile_definitions(eurosim_tests PRIVATE
  EUROSIM_MAPS_DIR="${EUROSIM_MAPS_DIR}"
  EUROSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  EUROSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  EUROSIM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz"
  EUROSIM_BINARY="$<TARGET_FILE:eurosim>")
add_dependencies(eurosim_tests eurosim)
# Sanitizer builds run everything 10-20x slower: fewer seeded matches (20) and random planner states (50)
# there, the full 1,000 and 150 in Release.
# The experiment CLI tests train fewer, shorter runs there (six of the ten experiments; two run twice).
if(EUROSIM_SANITIZE)
  target_compile_definitions(eurosim_tests PRIVATE EUROSIM_MATCH_RUNS=20 EUROSIM_FIELD_PLANNER_STATES=50 EUROSIM_MIRROR_SEEDS=2 EUROSIM_MIRROR_RECORD_SEEDS=1 EUROSIM_NAVMESH_RANDOM_MAPS=50 EUROSIM_SANITIZED_BUILD=1
                             EUROSIM_EXPERIMENT_FAST_ARGS="--fast --runs 2 --episodes 60")
endif()
eurosim_warnings(eurosim_tests)
gtest_discover_tests(eurosim_tests DISCOVERY_TIMEOUT 60)

if(EUROSIM_GUI)
  add_subdirectory(gui)
endif()

add_subdirectory(hostile)
add_subdirectory(net)
add_subdirectory(plot)

# The install, package and cluster tests (shell scripts; exit 77 = skipped, with the reason printed): the
# program installed into a temporary prefix and as a .deb, run with the clone hidden; the edge-cases
# experiment through GNU parallel and a single-node Slurm the test starts itself. Release builds only: they
# test what ships, and the sanitizer phase has no time for them.
if(NOT EUROSIM_SANITIZE)
  add_test(NAME Install.PrefixWithoutTheClone
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${EUROSIM_GUI})
  set(eurosim_system_tests Install.PrefixWithoutTheClone)
  if(EUROSIM_GUI)  # the package is built from the full (GUI) build
    add_test(NAME Install.DebianPackage
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
    list(APPEND eurosim_system_tests Install.DebianPackage)
  endif()
  add_test(NAME Cluster.GnuParallelTwoWorkers
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/parallel_test.sh $<TARGET_FILE:eurosim>)
  add_test(NAME Cluster.SingleNodeSlurm
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:eurosim>)
  list(APPEND eurosim_system_tests Cluster.GnuParallelTwoWorkers Cluster.SingleNodeSlurm)
  set_tests_properties(${eurosim_system_tests} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS system)
endif()
