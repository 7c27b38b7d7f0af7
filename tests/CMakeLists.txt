find_package(GTest REQUIRED)
include(GoogleTest)

# Reference data (../shared beside the repository) is found at run time through the
# SIXDOF_REFERENCE_DIR environment variable, defaulting to this path; tests that need it skip
# with a message when it is absent.
get_filename_component(SIXDOF_DEFAULT_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

add_library(sixdof_test_support STATIC support/reference.cc support/csv_table.cc support/run_command.cc)
target_include_directories(sixdof_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sixdof_test_support PUBLIC
  SIXDOF_DEFAULT_REFERENCE_DIR="${SIXDOF_DEFAULT_REFERENCE_DIR}"
  SIXDOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SIXDOF_CLI_PATH="$<TARGET_FILE:sixdof_cli>")
target_link_libraries(sixdof_test_support PUBLIC sixdof::sixdof GTest::gtest GTest::gtest_main)

# One executable per label keeps link time low; ctest sees every test case with its label.
foreach(label unit validation cli robustness)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*_test.cc)
  if(sources)
    add_executable(sixdof_${label}_tests ${sources})
    target_link_libraries(sixdof_${label}_tests PRIVATE sixdof_test_support)
    target_include_directories(sixdof_${label}_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
    add_dependencies(sixdof_${label}_tests sixdof_cli)
    gtest_discover_tests(sixdof_${label}_tests
      PROPERTIES LABELS ${label}
      DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

if(SIXDOF_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cc)
  if(bench_sources)
    add_executable(sixdof_bench ${bench_sources} bench/bench_scenarios.cc)
    target_link_libraries(sixdof_bench PRIVATE sixdof::sixdof sixdof_test_support benchmark::benchmark_main)
  endif()
  # The work-precision study (bench/work_precision.cc), with CVODE when libsundials-dev is
  # there (the library and the tests never depend on it).
  add_executable(sixdof_work_precision bench/work_precision.cc)
  target_link_libraries(sixdof_work_precision PRIVATE sixdof::sixdof sixdof_test_support)
  find_path(SUNDIALS_CVODE_INCLUDE_DIR cvode/cvode.h)
  set(sundials_libraries "")
  foreach(lib cvode nvecserial sunlinsoldense sunmatrixdense sunnonlinsolfixedpoint)
    find_library(SUNDIALS_${lib}_LIBRARY sundials_${lib})
    list(APPEND sundials_libraries ${SUNDIALS_${lib}_LIBRARY})
  endforeach()
  if(SUNDIALS_CVODE_INCLUDE_DIR AND NOT "${sundials_libraries}" MATCHES "NOTFOUND")
    target_sources(sixdof_work_precision PRIVATE bench/cvode_runner.cc)
    target_include_directories(sixdof_work_precision PRIVATE ${SUNDIALS_CVODE_INCLUDE_DIR})
    target_link_libraries(sixdof_work_precision PRIVATE ${sundials_libraries})
    target_compile_definitions(sixdof_work_precision PRIVATE SIXDOF_WITH_CVODE)
  else()
    message(STATUS "libsundials-dev not found: the work-precision study runs without CVODE")
  endif()
  # Instruction counts of the right-hand side under callgrind (bench/rhs_count.cc).
  add_executable(sixdof_rhs_count bench/rhs_count.cc bench/bench_scenarios.cc)
  target_link_libraries(sixdof_rhs_count PRIVATE sixdof::sixdof sixdof_test_support)
endif()

# Regression proof of refactorings: every shipped problem against recorded fingerprints.
add_executable(regression_fingerprint regression/fingerprint.cc)
add_test(NAME regression.shipped_problems
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/check.sh $<TARGET_FILE:sixdof_cli>
          $<TARGET_FILE:regression_fingerprint>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(regression.shipped_problems PROPERTIES LABELS regression TIMEOUT 600)

# The installed package seen from a downstream project (ctest -L package).
add_subdirectory(package)
