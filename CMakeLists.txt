cmake_minimum_required(VERSION 3.22)
project(EuroSim VERSION 0.1.0 LANGUAGES CXX)

# Options ------------------------------------------------------------------------------------------------------
option(EUROSIM_GUI "Build the SDL2 + OpenGL3 + Dear ImGui workbench (render library and GUI tests)" ON)
option(EUROSIM_TESTS "Build the GoogleTest suite" ON)
option(EUROSIM_BENCH "Build the Google Benchmark programs" ON)
option(EUROSIM_FUZZ "Build only the engine and its libFuzzer targets (needs clang; see tests/fuzz)" OFF)
set(EUROSIM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(cmake/EuroSimTargets.cmake)

if(EUROSIM_SANITIZE)
  add_compile_options(-fsanitize=${EUROSIM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${EUROSIM_SANITIZE})
endif()
if(EUROSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage instrumentation of everything the targets call
endif()

# Third-party packages, all from Debian -------------------------------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# The source tree's data, for the tests and benchmarks only: the program itself finds its data at run time
# (app/DataPaths.h) and carries no source or build path.
set(EUROSIM_MAPS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/maps")
set(EUROSIM_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

# Install layout (GNU): bin/eurosim and share/eurosim/{maps,policies,assets}; the program looks for its data
# at EUROSIM_DATA_RELATIVE from its own folder.
set(CMAKE_INSTALL_DOCDIR "share/doc/eurosim" CACHE PATH "Documentation folder (relative to the prefix)")
include(GNUInstallDirs)
file(RELATIVE_PATH EUROSIM_DATA_RELATIVE "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/eurosim")

add_subdirectory(core)
# Fuzzing: the engine instrumented for coverage, and the fuzz targets; nothing else.
if(EUROSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EUROSIM_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(workbench)
add_subdirectory(plot)
add_subdirectory(net)
if(EUROSIM_GUI)
  add_subdirectory(render)
endif()
add_subdirectory(app)
include(cmake/EuroSimInstall.cmake)
include(cmake/EuroSimPackage.cmake)

if(EUROSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EUROSIM_BENCH)
  add_subdirectory(bench)
endif()
