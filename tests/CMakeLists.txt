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
    # A GTEST_SKIP (reference data or gnuplot missing) shows as "Skipped" in ctest, not "Passed".
    gtest_discover_tests(sixdof_${label}_tests
      PROPERTIES LABELS ${label} SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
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
  # The robust design's objective along one variable (bench/robust_sweep.cc).
  add_executable(sixdof_robust_sweep bench/robust_sweep.cc)
  target_link_libraries(sixdof_robust_sweep PRIVATE sixdof::sixdof)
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
add_subdirectory(mpi)

# libFuzzer targets (#15): configure a clang build with
#   -DSIXDOF_BUILD_FUZZERS=ON -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
# Each target gets a ctest "fuzz.<name>" (label fuzz) that runs it for SIXDOF_FUZZ_SECONDS from
# its seed corpus (the files of problems/ of its kind and tests/fuzz/seeds/).
option(SIXDOF_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
set(SIXDOF_FUZZ_SECONDS 60 CACHE STRING "Seconds of each fuzz smoke test")
if(SIXDOF_BUILD_FUZZERS)
  set(fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  set(p ${PROJECT_SOURCE_DIR}/problems)
  file(GLOB_RECURSE fuzz_problem_seeds ${p}/*.toml)
  list(FILTER fuzz_problem_seeds EXCLUDE REGEX "/(optimize|fit|montecarlo)\\.toml$")
  file(GLOB fuzz_optimize_seeds ${p}/optimize/finner_resonance/optimize.toml ${p}/optimize/finner_range/optimize.toml)
  file(GLOB fuzz_fit_seeds ${p}/fit/spark_range/fit.toml)
  file(GLOB fuzz_montecarlo_seeds ${p}/montecarlo/*/montecarlo.toml)
  file(GLOB fuzz_measurement_seeds ${p}/fit/*/*.csv)
  file(GLOB fuzz_deck_seeds ${p}/legacy/*.dat)
  file(GLOB fuzz_memtab_seeds ${fuzz_dir}/seeds/memtab/*)
  file(GLOB fuzz_table_seeds ${fuzz_dir}/seeds/table_csv/*)
  file(GLOB fuzz_thrust_seeds ${fuzz_dir}/seeds/thrust_curve/*)
  file(GLOB fuzz_sounding_seeds ${fuzz_dir}/seeds/sounding/*)
  set(problem_fuzz_args ${p} ${fuzz_problem_seeds})
  set(optimization_fuzz_args ${p}/optimize/finner_resonance ${fuzz_optimize_seeds})
  set(fit_fuzz_args ${p}/fit/spark_range ${fuzz_fit_seeds})
  set(montecarlo_fuzz_args ${p}/montecarlo/basic_finner_dispersion ${fuzz_montecarlo_seeds})
  set(measurements_fuzz_args ${p} ${fuzz_measurement_seeds})
  set(deck_fuzz_args ${p}/legacy ${fuzz_deck_seeds})
  set(memtab_fuzz_args ${p} ${fuzz_memtab_seeds})
  set(table_csv_fuzz_args ${p} ${fuzz_table_seeds})
  set(thrust_curve_fuzz_args ${p} ${fuzz_thrust_seeds})
  set(sounding_fuzz_args ${p} ${fuzz_sounding_seeds})
  foreach(target problem_fuzz optimization_fuzz fit_fuzz montecarlo_fuzz measurements_fuzz deck_fuzz
                 memtab_fuzz table_csv_fuzz thrust_curve_fuzz sounding_fuzz)
    add_executable(${target} ${fuzz_dir}/${target}.cc)
    target_link_libraries(${target} PRIVATE sixdof::sixdof)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz.${target}
      COMMAND bash ${fuzz_dir}/run_fuzz.sh $<TARGET_FILE:${target}> ${SIXDOF_FUZZ_SECONDS} ${${target}_args})
    set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 900)
  endforeach()
endif()
