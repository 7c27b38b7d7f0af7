# ctest -L package: the installed library as a downstream project sees it. A fixture installs
# the already-built tree (cmake --install, no second build) into a temporary prefix in the build
# folder; package.downstream configures, builds and runs downstream/ (find_package(sixdof 0.2)
# + sixdof::sixdof) against it, package.public_headers checks that the installed headers need
# nothing of src/ or the build tree (headers/; with SIXDOF_PACKAGE_TEST_EACH_HEADER=ON it
# compiles every one on its own, about 100 s of CPU more); the cleanup test removes the prefix
# and both builds. Any failure, including a dependency whose CMake config is missing, fails the
# test (none skips).
option(SIXDOF_PACKAGE_TEST_EACH_HEADER "package.public_headers: compile every header alone" OFF)
set(work_dir ${CMAKE_BINARY_DIR}/package_test)
set(script ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set(common_args
  -DWORK_DIR=${work_dir}
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DCONFIG=$<CONFIG>
  -DVERSION=${PROJECT_VERSION}
  -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
  -DBINDIR=${CMAKE_INSTALL_BINDIR}
  -DDOCDIR=${CMAKE_INSTALL_DOCDIR}
  -DGENERATOR=${CMAKE_GENERATOR}
  -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
foreach(step install downstream public_headers cleanup)
  add_test(NAME package.${step} COMMAND ${CMAKE_COMMAND} ${common_args} -DSTEP=${step}
           -DEACH_HEADER=${SIXDOF_PACKAGE_TEST_EACH_HEADER} -P ${script})
  set_tests_properties(package.${step} PROPERTIES LABELS package TIMEOUT 300)
endforeach()
if(SIXDOF_PACKAGE_TEST_EACH_HEADER)
  set_tests_properties(package.public_headers PROPERTIES TIMEOUT 1800)
endif()
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP sixdof_package)
set_tests_properties(package.downstream package.public_headers PROPERTIES
  FIXTURES_REQUIRED sixdof_package)
set_tests_properties(package.cleanup PROPERTIES FIXTURES_CLEANUP sixdof_package)
