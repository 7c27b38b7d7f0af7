find_package(GTest REQUIRED)
include(GoogleTest)

# Reference data (../shared beside the repository) is found at run time through the
# SIXDOF_REFERENCE_DIR environment variable, defaulting to this path; tests that need it skip
# with a message when it is absent.
get_filename_component(SIXDOF_DEFAULT_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

add_library(sixdof_test_support STATIC support/reference.cc support/csv_table.cc support/run_command.cc
  support/format_page_check.cc)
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
    add_executable(sixdof_bench ${bench_sources})
    target_link_libraries(sixdof_bench PRIVATE sixdof::sixdof sixdof_test_support benchmark::benchmark_main)
  endif()
endif()

# Regression proof of refactorings: every shipped problem against recorded fingerprints.
add_executable(regression_fingerprint regression/fingerprint.cc)
add_test(NAME regression.shipped_problems
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/regression/check.sh $<TARGET_FILE:sixdof_cli>
          $<TARGET_FILE:regression_fingerprint>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(regression.shipped_problems PROPERTIES LABELS regression TIMEOUT 600)
