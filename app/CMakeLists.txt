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
  TeleopCommand.cpp
  LiveCommand.cpp
  KeysCommand.cpp
  StopSignal.cpp
  ExperimentCommand.cpp
  ExperimentFigures.cpp
  DataPaths.cpp
  DoctorCommand.cpp
  ClusterScripts.cpp
)
# Sixteen of these files parse and compile CLI11 (about 11 s of CPU each at -O2): built as a few unity
# batches, each pays that once. The files keep their helpers in anonymous namespaces with distinct names.
set_target_properties(eurosim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
find_package(Threads REQUIRED)
target_link_libraries(eurosim PRIVATE eurosim::core eurosim::workbench eurosim::plot eurosim::net CLI11::CLI11 Threads::Threads)
# No path of the source or build tree goes into the program: only where its data lies relative to itself
# (../share/eurosim; DataPaths.h). tests/install checks the installed binary for both trees' paths.
target_compile_definitions(eurosim PRIVATE EUROSIM_DATA_RELATIVE="${EUROSIM_DATA_RELATIVE}")
install(TARGETS eurosim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The manual page, from `eurosim --help` and eurosim.h2m (Debian's help2man).
find_program(EUROSIM_HELP2MAN help2man)
if(EUROSIM_HELP2MAN)
  add_custom_command(OUTPUT eurosim.1.gz
    COMMAND sh -c "env -u DISPLAY -u WAYLAND_DISPLAY '${EUROSIM_HELP2MAN}' --no-info --include='${CMAKE_CURRENT_SOURCE_DIR}/eurosim.h2m' --name='simulator and strategy workbench for a Eurobot 2015 robot' '$<TARGET_FILE:eurosim>' | gzip -9n > eurosim.1.gz"
    DEPENDS eurosim eurosim.h2m VERBATIM)
  add_custom_target(eurosim_man ALL DEPENDS eurosim.1.gz)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/eurosim.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no manual page (apt-get install help2man)")
endif()

# A build-tree run finds its data the way an installed one does: CMake makes the data folder beside the
# program (build/share/eurosim) with links to the source tree's folders, at configure time.
get_filename_component(EUROSIM_STAGED_DATA "${CMAKE_CURRENT_BINARY_DIR}/${EUROSIM_DATA_RELATIVE}" ABSOLUTE)
file(MAKE_DIRECTORY "${EUROSIM_STAGED_DATA}")
foreach(link_target IN ITEMS "maps=maps" "policies=assets/policies" "assets=assets")
  string(REPLACE "=" ";" link_target "${link_target}")
  list(GET link_target 0 link_name)
  list(GET link_target 1 target)
  file(CREATE_LINK "${CMAKE_SOURCE_DIR}/${target}" "${EUROSIM_STAGED_DATA}/${link_name}" SYMBOLIC)
endforeach()
if(EUROSIM_GUI)
  target_link_libraries(eurosim PRIVATE eurosim::render)
  target_compile_definitions(eurosim PRIVATE EUROSIM_HAS_GUI=1)
endif()
eurosim_warnings(eurosim)
