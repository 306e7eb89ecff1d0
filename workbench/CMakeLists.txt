# eurosim::workbench — the GUI's model: match sessions, the map editor, training jobs, the live view and the
# settings. Headless and testable: no SDL, ImGui or OpenGL (render draws it), no ZeroMQ (app wires a live
# source in through core/telemetry's FrameSource).
add_library(eurosim_workbench
  MapEditor.cpp
  TrainingJob.cpp
  MatchSession.cpp
  WorkbenchModel.cpp
  ScriptCommands.cpp
  GridEpisode.cpp
  LiveView.cpp
  TeleopSession.cpp
  Settings.cpp
)
add_library(eurosim::workbench ALIAS eurosim_workbench)
target_include_directories(eurosim_workbench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eurosim_workbench PUBLIC eurosim::core)
eurosim_warnings(eurosim_workbench)
