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

# The translation units that need Ceres' solver, Ipopt, NLopt or MPI (the back ends; their
# shared libraries are most of a process' start-up): in the library as any other, but the
# sixdof command loads them on first use from a module (below).
set(SIXDOF_BACKEND_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/identification/fit.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/identification/fit_uncertainty.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/optimization/ipopt_adapter.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/optimization/nlopt_adapter.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/study/mpi_distributor.cc)
list(REMOVE_ITEM SIXDOF_LIBRARY_SOURCES ${SIXDOF_BACKEND_SOURCES})

# MPI for the Monte Carlo distributor (include/sixdof/study/distributor.h), on when found. The
# glob above always compiles study/mpi_distributor.cc: without SIXDOF_WITH_MPI it is empty. MPI
# stays private (no MPI type in a public header); GLOBAL: the static library's consumers in
# other folders (tests/) link MPI::MPI_CXX too. sixdofConfig.cmake finds MPI for them likewise.
find_package(MPI COMPONENTS CXX GLOBAL)
option(SIXDOF_WITH_MPI "Distribute Monte Carlo samples on MPI ranks (needs MPI)" ${MPI_CXX_FOUND})
if(SIXDOF_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SIXDOF_WITH_MPI is ON but no MPI (C++) was found")
endif()

# toml++ header-only, compiled into its one translation unit (input/toml_document.cc): no
# libtomlplusplus.so to load at every start of `sixdof` (issue #16) and nothing for a user of
# the static library to find or link.
# (Its include directory is added to the targets below, without its link library.)
set_source_files_properties(input/toml_document.cc PROPERTIES COMPILE_DEFINITIONS "TOML_HEADER_ONLY=1")

# The compile settings and link dependencies of the library's translation units.
function(sixdof_library_settings target)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # header-only, in .cc files only (input/toml_document.cc, core/json_writer.cc,
  # core/format_number.cc): their headers, and nothing for a user to link or find (not even an
  # empty entry in the exported link interface)
  target_include_directories(${target} SYSTEM PRIVATE
    $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>
    $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>
    $<TARGET_PROPERTY:fmt::fmt-header-only,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_features(${target} PUBLIC cxx_std_20)  # the public headers are C++20
  target_compile_definitions(${target} PUBLIC SIXDOF_VERSION="${PROJECT_VERSION}")
  # -fno-math-errno: sqrt and friends inline, without the errno branch (no value changes)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)
  target_link_libraries(${target}
    PUBLIC Eigen3::Eigen Ceres::ceres
    PRIVATE NLopt::nlopt PkgConfig::IPOPT)
  if(SIXDOF_WITH_MPI)
    target_link_libraries(${target} PRIVATE MPI::MPI_CXX)
    target_compile_definitions(${target} PRIVATE SIXDOF_WITH_MPI=1)
  endif()
endfunction()

# Everything but the back ends, compiled once for the library and the sixdof command.
add_library(sixdof_core OBJECT ${SIXDOF_LIBRARY_SOURCES} ${SIXDOF_GIT_DESCRIPTION_CC})
add_dependencies(sixdof_core sixdof_git_description)
sixdof_library_settings(sixdof_core)

add_library(sixdof $<TARGET_OBJECTS:sixdof_core> ${SIXDOF_BACKEND_SOURCES})
add_library(sixdof::sixdof ALIAS sixdof)
# Public headers: include/sixdof/ (installed); private ones: src/ (never installed, and never
# included by a public header).
sixdof_library_settings(sixdof)

# The sixdof command: the library's objects without the back ends, linked against none of their
# libraries, so that `sixdof --version` or `sixdof run` loads only the C++ runtime
# (issue #16). `fit`, `optimize` and an MPI-launched `montecarlo` load sixdof_backends.so, the
# back ends and their libraries, on first use (cli/lazy_backends.cc), from
# <bin>/SIXDOF_BACKENDS_PATH: <prefix>/<libdir>/sixdof/ when installed, build/lib/sixdof/ here.
# The module takes the library's functions and variables from the executable, which exports
# just those (cmake/backend_exports.cmake: the module's undefined symbols as a dynamic list),
# and binds its own functions to itself (-Bsymbolic-functions: the executable's forwarders of
# the same names are not the module's).
file(RELATIVE_PATH SIXDOF_BACKENDS_DIR /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR}/sixdof)
set(SIXDOF_BACKENDS_PATH ${SIXDOF_BACKENDS_DIR}/sixdof_backends.so)
cmake_path(ABSOLUTE_PATH SIXDOF_BACKENDS_DIR BASE_DIRECTORY ${PROJECT_BINARY_DIR}/bin NORMALIZE
           OUTPUT_VARIABLE SIXDOF_BACKENDS_BUILD_DIR)

file(GLOB SIXDOF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
list(REMOVE_ITEM SIXDOF_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/backend_module.cc)
add_executable(sixdof_cli ${SIXDOF_CLI_SOURCES} $<TARGET_OBJECTS:sixdof_core>)
set_target_properties(sixdof_cli PROPERTIES OUTPUT_NAME sixdof
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(sixdof_cli SYSTEM PRIVATE
  $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_include_directories(sixdof_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/include $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(sixdof_cli PRIVATE SIXDOF_VERSION="${PROJECT_VERSION}"
  SIXDOF_BACKENDS_PATH="${SIXDOF_BACKENDS_PATH}" $<$<BOOL:${SIXDOF_WITH_MPI}>:SIXDOF_WITH_MPI=1>)
target_compile_options(sixdof_cli PRIVATE -Wall -Wextra -Wpedantic -fno-math-errno)
target_link_libraries(sixdof_cli PRIVATE Eigen3::Eigen CLI11::CLI11
  nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

add_library(sixdof_backends MODULE ${SIXDOF_BACKEND_SOURCES}
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/backend_module.cc)
set_target_properties(sixdof_backends PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${SIXDOF_BACKENDS_BUILD_DIR})
sixdof_library_settings(sixdof_backends)
target_link_options(sixdof_backends PRIVATE -Wl,-Bsymbolic-functions)
set(SIXDOF_BACKEND_EXPORTS ${CMAKE_CURRENT_BINARY_DIR}/backend_exports.list)
add_custom_command(OUTPUT ${SIXDOF_BACKEND_EXPORTS}
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DMODULE=$<TARGET_FILE:sixdof_backends>
          -DOUT=${SIXDOF_BACKEND_EXPORTS} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/backend_exports.cmake
  DEPENDS sixdof_backends $<TARGET_FILE:sixdof_backends> cmake/backend_exports.cmake VERBATIM)
add_custom_target(sixdof_backend_exports DEPENDS ${SIXDOF_BACKEND_EXPORTS})
add_dependencies(sixdof_cli sixdof_backend_exports)
target_link_options(sixdof_cli PRIVATE -Wl,--dynamic-list=${SIXDOF_BACKEND_EXPORTS})
set_property(TARGET sixdof_cli APPEND PROPERTY LINK_DEPENDS ${SIXDOF_BACKEND_EXPORTS})

# Installation and the CMake package: find_package(sixdof 0.2) + sixdof::sixdof (and the CLI
# as sixdof::cli). The config (cmake/sixdofConfig.cmake.in) finds Eigen and Ceres (public) and,
# for the static library, its private link dependencies NLopt and Ipopt (pkg-config).
include(CMakePackageConfigHelpers)
set(SIXDOF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sixdof)
set_target_properties(sixdof PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set_target_properties(sixdof_cli PROPERTIES EXPORT_NAME cli)
install(TARGETS sixdof sixdof_cli EXPORT sixdofTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sixdof_backends LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/sixdof)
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
