# Tests of the render library: pure view math, polygon filling and picking, the board's input handling on
# ImGui's null backend (no display needed), and a headless screenshot of the real map (run under xvfb-run;
# skipped without a display unless EUROSIM_REQUIRE_DISPLAY=1).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # BoardViewTest drives ImGui directly

add_executable(eurosim_gui_tests
  ScreenshotTest.cpp
  WorkbenchScreenshotTest.cpp
  TeleopScreenshotTest.cpp
  ChartScreenshotTest.cpp
  ReplayChartsScreenshotTest.cpp
  LineChartInputTest.cpp
  ViewTransformTest.cpp
  PolygonFillTest.cpp
  PickTest.cpp
  BoardViewTest.cpp
  LayoutFileTest.cpp
  ThemeTest.cpp
  WidgetsTest.cpp
)
target_link_libraries(eurosim_gui_tests PRIVATE eurosim::render eurosim::core GTest::gtest_main
  PkgConfig::STB PkgConfig::IMGUI)
target_compile_definitions(eurosim_gui_tests PRIVATE EUROSIM_MAPS_DIR="${EUROSIM_MAPS_DIR}"
  EUROSIM_DEFAULT_POLICY="${EUROSIM_ASSETS_DIR}/policies/default.json"
  EUROSIM_THEME="${EUROSIM_ASSETS_DIR}/theme/board.json"
  EUROSIM_BINARY="$<TARGET_FILE:eurosim>")
add_dependencies(eurosim_gui_tests eurosim)
eurosim_warnings(eurosim_gui_tests)
gtest_discover_tests(eurosim_gui_tests DISCOVERY_TIMEOUT 60)
