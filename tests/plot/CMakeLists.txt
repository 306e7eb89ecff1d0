# Tests of the headless plot library (eurosim::plot): pixels, PNG bytes, layout geometry. No GUI packages.
add_executable(eurosim_plot_tests PlotTest.cpp)
# libstb for stbi_load_from_memory, to decode the PNGs the library writes.
target_link_libraries(eurosim_plot_tests PRIVATE eurosim::plot ${EUROSIM_STB_LIBRARY} GTest::gtest_main)
eurosim_warnings(eurosim_plot_tests)
gtest_discover_tests(eurosim_plot_tests DISCOVERY_TIMEOUT 60)
