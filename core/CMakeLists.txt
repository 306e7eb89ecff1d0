# eurosim::core — the engine. Eigen and a JSON library only: no SDL, ImGui, OpenGL or ZeroMQ.
add_library(eurosim_core
  Version.cpp
  common/AtomicFile.cpp
  common/JsonReader.cpp
  common/Text.cpp
  common/Statistics.cpp
  common/Hash.cpp
  world/BoardState.cpp
  world/Geometry.cpp
  world/Map.cpp
  world/MapDrawing.cpp
  world/MapFile.cpp
  world/MapSummary.cpp
  world/MapValidation.cpp
  world/Scoring.cpp
  world/TeamFrame.cpp
  grid/GridEnv.cpp
  grid/GridSolver.cpp
  grid/GridBeam.cpp
  grid/GreedyCompletion.cpp
  grid/GridLocalSearch.cpp
  grid/MapGenerator.cpp
  learn/Features.cpp
  learn/LinearQ.cpp
  learn/Mlp.cpp
  learn/QFunction.cpp
  learn/SarsaTrainer.cpp
  learn/Recipes.cpp
  learn/PolicyFile.cpp
  learn/Training.cpp
  learn/Evaluation.cpp
  goap/Domain.cpp
  goap/GridDomain.cpp
  goap/Planner.cpp
  goap/GridPolicyRater.cpp
  goap/Explanation.cpp
  goap/StateFile.cpp
  goap/FieldDomain.cpp
  goap/FieldFeatures.cpp
  goap/FieldPolicyRater.cpp
  nav/NavMesh.cpp
  nav/PathQuery.cpp
  motion/MotionModel.cpp
  match/Match.cpp
  match/Sensors.cpp
  match/MatchRecord.cpp
  telemetry/Telemetry.cpp
  telemetry/PayloadReader.cpp
  telemetry/Commands.cpp
  telemetry/LiveState.cpp
  telemetry/Recording.cpp
  experiment/Experiments.cpp
  experiment/Runner.cpp
  experiment/Report.cpp
  match/NavMeshNavigator.cpp
  match/NavTravel.cpp
  field/FieldModel.cpp
  field/FieldSolver.cpp
  field/FieldTrainer.cpp
  field/PlanFile.cpp
)
add_library(eurosim::core ALIAS eurosim_core)
target_include_directories(eurosim_core PUBLIC ${PROJECT_SOURCE_DIR})  # includes are paths from the repository root
find_package(Threads REQUIRED)  # training runs on two threads (learn/Training)
target_link_libraries(eurosim_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(eurosim_core PRIVATE EUROSIM_VERSION="${PROJECT_VERSION}")
eurosim_warnings(eurosim_core)
