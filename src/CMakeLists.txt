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
  ${CMAKE_CURRENT_SOURCE_DIR}/input/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/problem/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/legacy/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/study/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/optimization/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/identification/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/*.cc)

# The build's `git describe` (core/provenance.h GitDescription): written at configure time and
# refreshed by every build, rewritten only when it changed (src/git_describe.cmake).
set(SIXDOF_GIT_DESCRIPTION_CC ${CMAKE_CURRENT_BINARY_DIR}/git_description.cc)
set(SIXDOF_GIT_DESCRIBE_ARGS -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SIXDOF_GIT_DESCRIPTION_CC}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/git_describe.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${SIXDOF_GIT_DESCRIBE_ARGS})
add_custom_target(sixdof_git_description COMMAND ${CMAKE_COMMAND} ${SIXDOF_GIT_DESCRIBE_ARGS}
                  BYPRODUCTS ${SIXDOF_GIT_DESCRIPTION_CC} VERBATIM)

add_library(sixdof ${SIXDOF_LIBRARY_SOURCES} ${SIXDOF_GIT_DESCRIPTION_CC})
add_dependencies(sixdof sixdof_git_description)
add_library(sixdof::sixdof ALIAS sixdof)
# Public headers: include/sixdof/ (installed); private ones: src/ (never installed, and never
# included by a public header).
target_include_directories(sixdof
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(sixdof PUBLIC cxx_std_20)  # the public headers are C++20
target_compile_definitions(sixdof PUBLIC SIXDOF_VERSION="${PROJECT_VERSION}")
target_compile_options(sixdof PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(sixdof
  PUBLIC Eigen3::Eigen Ceres::ceres
  PRIVATE tomlplusplus::tomlplusplus NLopt::nlopt PkgConfig::IPOPT)

# MPI for the Monte Carlo distributor (include/sixdof/study/distributor.h), on when found. The
# glob above always compiles study/mpi_distributor.cc: without SIXDOF_WITH_MPI it is empty. MPI
# stays private (no MPI type in a public header); GLOBAL: the static library's consumers in
# other folders (tests/) link MPI::MPI_CXX too. sixdofConfig.cmake finds MPI for them likewise.
find_package(MPI COMPONENTS CXX GLOBAL)
option(SIXDOF_WITH_MPI "Distribute Monte Carlo samples on MPI ranks (needs MPI)" ${MPI_CXX_FOUND})
if(SIXDOF_WITH_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "SIXDOF_WITH_MPI is ON but no MPI (C++) was found")
  endif()
  target_link_libraries(sixdof PRIVATE MPI::MPI_CXX)
  target_compile_definitions(sixdof PRIVATE SIXDOF_WITH_MPI=1)
endif()

file(GLOB SIXDOF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(sixdof_cli ${SIXDOF_CLI_SOURCES})
set_target_properties(sixdof_cli PROPERTIES OUTPUT_NAME sixdof
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(sixdof_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sixdof_cli PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(sixdof_cli PRIVATE sixdof::sixdof CLI11::CLI11)

# Installation and the CMake package: find_package(sixdof 0.2) + sixdof::sixdof (and the CLI
# as sixdof::cli). The config (cmake/sixdofConfig.cmake.in) finds Eigen and Ceres (public) and,
# for the static library, its private link dependencies toml++, NLopt and Ipopt (pkg-config).
include(CMakePackageConfigHelpers)
set(SIXDOF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sixdof)
set_target_properties(sixdof PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set_target_properties(sixdof_cli PROPERTIES EXPORT_NAME cli)
install(TARGETS sixdof sixdof_cli EXPORT sixdofTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/sixdof
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT sixdofTargets NAMESPACE sixdof:: DESTINATION ${SIXDOF_CMAKE_DIR})
get_target_property(SIXDOF_LIBRARY_TYPE sixdof TYPE)
configure_package_config_file(cmake/sixdofConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sixdofConfig.cmake INSTALL_DESTINATION ${SIXDOF_CMAKE_DIR})
# 0.x: a minor release may change the API, so 0.2 accepts 0.2.* only.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sixdofConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sixdofConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/sixdofConfigVersion.cmake DESTINATION ${SIXDOF_CMAKE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR})
