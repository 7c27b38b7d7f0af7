cmake_minimum_required(VERSION 3.25)
project(sixdof VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SIXDOF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SIXDOF_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
# JSON read back from result folders by the CLI (plot, export); header-only, the CLI only.
find_package(nlohmann_json 3.11 REQUIRED)
# Shortest number text (core/format_number.cc: Dragonbox); header-only, in that file only.
find_package(fmt 9.1 REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

# Install layout (lib/, include/, bin/, lib/cmake/sixdof/, share/doc/sixdof/): src/CMakeLists.txt.
include(GNUInstallDirs)
add_subdirectory(src)

if(SIXDOF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
