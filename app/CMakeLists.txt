# The `eurosim` executable: the GUI by default, subcommands for the headless jobs.
add_executable(eurosim
  main.cpp
  Cli.cpp
  MapCommands.cpp
  GuiCommand.cpp
  GridCommands.cpp
  FieldSolveCommand.cpp
  FieldTrainCommand.cpp
  TrainCommands.cpp
  PlanCommand.cpp
  SimCommand.cpp
  RobotCommand.cpp
  LiveCommand.cpp
  KeysCommand.cpp
  StopSignal.cpp
  ExperimentCommand.cpp
  ExperimentFigures.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(eurosim PRIVATE eurosim::core eurosim::plot eurosim::net CLI11::CLI11 Threads::Threads)
target_compile_definitions(eurosim PRIVATE
  EUROSIM_MAPS_DIR="${EUROSIM_MAPS_DIR}"
  EUROSIM_DEFAULT_MAP="${EUROSIM_MAPS_DIR}/eurobot2015.json"
  EUROSIM_DEFAULT_POLICY="${CMAKE_SOURCE_DIR}/policies/default.json")
if(EUROSIM_GUI)
  target_link_libraries(eurosim PRIVATE eurosim::render)
  target_compile_definitions(eurosim PRIVATE EUROSIM_HAS_GUI=1)
endif()
eurosim_warnings(eurosim)
