# eurosim::render — SDL2 + OpenGL3 + Dear ImGui: the board view and the workbench window (and its headless
# screenshot path). Depends on the core; the core never depends on it.
find_package(SDL2 REQUIRED)
find_package(OpenGL REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libimgui-dev: libimgui.a with the SDL2 and OpenGL3 backends; its pkg-config file pulls in stb.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(eurosim_render
  BoardView.cpp
  Gui.cpp
  PolygonFill.cpp
  Theme.cpp
  OverlayTexture.cpp
  Plots.cpp
  Widgets.cpp
  WorkbenchWindow.cpp
  MapPanel.cpp
  MatchPanel.cpp
  PlanPanel.cpp
  EditorPanel.cpp
  TrainingPanel.cpp
  LivePanel.cpp
  TeleopPanel.cpp
  HelpPanel.cpp
)
add_library(eurosim::render ALIAS eurosim_render)
target_include_directories(eurosim_render PUBLIC ${PROJECT_SOURCE_DIR})
# Third-party headers are SYSTEM so that the project's warning flags apply to our code only.
target_include_directories(eurosim_render SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS})
target_link_libraries(eurosim_render
  PUBLIC eurosim::workbench
  PRIVATE SDL2::SDL2 PkgConfig::IMGUI OpenGL::GL ${CMAKE_DL_LIBS})
eurosim_warnings(eurosim_render)
