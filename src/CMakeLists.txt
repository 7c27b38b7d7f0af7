# The library: every folder of src/ except cli/. Template bodies live in .cc files and are
# instantiated for the fixed scalar set (core/scalar.h), which keeps rebuilds cheap.
file(GLOB_RECURSE SIXDOF_LIBRARY_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/input/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/math/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/environment/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/dynamics/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/simulation/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/problem/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/optimization/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/identification/*.cc)

add_library(sixdof ${SIXDOF_LIBRARY_SOURCES})
add_library(sixdof::sixdof ALIAS sixdof)
target_include_directories(sixdof
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sixdof PUBLIC SIXDOF_VERSION="${PROJECT_VERSION}")
target_compile_options(sixdof PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(sixdof
  PUBLIC Eigen3::Eigen Ceres::ceres
  PRIVATE tomlplusplus::tomlplusplus NLopt::nlopt PkgConfig::IPOPT)

file(GLOB SIXDOF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(sixdof_cli ${SIXDOF_CLI_SOURCES})
set_target_properties(sixdof_cli PROPERTIES OUTPUT_NAME sixdof
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(sixdof_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sixdof_cli PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(sixdof_cli PRIVATE sixdof::sixdof CLI11::CLI11)
