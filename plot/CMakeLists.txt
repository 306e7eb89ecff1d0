# eurosim::plot — headless report figures (box plots, heat maps, line and bar charts) drawn into PNG files.
# stb_truetype and stb_image_write only (Debian libstb-dev, implementations in libstb); no SDL, GL or ImGui.
# Fonts: DejaVu Sans at run time, from Debian's fonts-dejavu-core or wherever fontconfig finds it (or
# $EUROSIM_FONT); nothing is bundled.
find_package(Fontconfig REQUIRED)
find_library(EUROSIM_STB_LIBRARY NAMES stb REQUIRED)
find_path(EUROSIM_STB_INCLUDE_DIR NAMES stb/stb_truetype.h REQUIRED)

add_library(eurosim_plot
  Axis.cpp
  Canvas.cpp
  Font.cpp
  Frame.cpp
  Charts.cpp
  BoxPlot.cpp
  HeatMap.cpp
  LineChart.cpp
  BarCharts.cpp
)
add_library(eurosim::plot ALIAS eurosim_plot)
# Included as "plot/Canvas.h", "plot/Charts.h".
target_include_directories(eurosim_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(eurosim_plot SYSTEM PRIVATE ${EUROSIM_STB_INCLUDE_DIR})
# The core's chart model (ticks, colour scales, series, box items) is part of plot's headers; the core also
# writes the files (write_file_atomically).
target_link_libraries(eurosim_plot PUBLIC eurosim::core PRIVATE ${EUROSIM_STB_LIBRARY} Fontconfig::Fontconfig)
eurosim_warnings(eurosim_plot)
