# The steps of ctest -L package (tests/package/CMakeLists.txt), run as
#   cmake -DSTEP=install|downstream|public_headers|cleanup -DWORK_DIR=... -DSOURCE_DIR=...
#         -DBUILD_DIR=... -DCONFIG=... -DVERSION=... -DLIBDIR=... -DBINDIR=... -DDOCDIR=...
#         -DGENERATOR=... -DMAKE_PROGRAM=...
#         -DCXX_COMPILER=... [-DCXX_COMPILER_LAUNCHER=...] [-DEACH_HEADER=ON] -P package_test.cmake
# WORK_DIR holds prefix/ (the installation) and one build folder per downstream project.
cmake_minimum_required(VERSION 3.25)

set(prefix ${WORK_DIR}/prefix)

# Runs a command; on failure prints its output and fails the test. Output in `<out_var>`.
function(run out_var)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 1500)
  if(NOT code EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${code}): ${command}\n--- stdout:\n${out}\n--- stderr:\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# Configures and builds the CMake project SOURCE_DIR/tests/package/<name> against the prefix
# only (no package registry, so a build tree or another installation cannot stand in); extra
# arguments go to the configure step.
function(build_against_prefix name build_type)
  set(build ${WORK_DIR}/${name})
  file(REMOVE_RECURSE ${build})
  set(args -S ${SOURCE_DIR}/tests/package/${name} -B ${build} -G ${GENERATOR}
      -DCMAKE_BUILD_TYPE=${build_type} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
      -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON
      -DCMAKE_FIND_PACKAGE_NO_SYSTEM_PACKAGE_REGISTRY=ON ${ARGN})
  if(MAKE_PROGRAM)
    list(APPEND args -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
  endif()
  if(CXX_COMPILER_LAUNCHER)
    list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER})
  endif()
  run(out ${CMAKE_COMMAND} ${args})
  # The package found must be the one just installed.
  file(STRINGS ${build}/CMakeCache.txt found REGEX "^sixdof_DIR:")
  if(NOT found STREQUAL "sixdof_DIR:PATH=${prefix}/${LIBDIR}/cmake/sixdof")
    message(FATAL_ERROR "${name}: found '${found}', expected sixdof_DIR=${prefix}/${LIBDIR}/cmake/sixdof")
  endif()
  run(out ${CMAKE_COMMAND} --build ${build} -j2)
endfunction()

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE ${WORK_DIR})
  set(config_args)
  if(CONFIG)
    set(config_args --config ${CONFIG})
  endif()
  run(out ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} ${config_args})
  foreach(file ${LIBDIR}/libsixdof.a ${BINDIR}/sixdof ${LIBDIR}/sixdof/sixdof_backends.so
               ${LIBDIR}/cmake/sixdof/sixdofConfig.cmake
               ${LIBDIR}/cmake/sixdof/sixdofConfigVersion.cmake
               ${LIBDIR}/cmake/sixdof/sixdofTargets.cmake ${DOCDIR}/LICENSE)
    if(NOT EXISTS ${prefix}/${file})
      message(FATAL_ERROR "not installed: ${prefix}/${file}")
    endif()
  endforeach()
  # Exactly include/ (all public headers), and nothing else.
  file(GLOB_RECURSE expected RELATIVE ${SOURCE_DIR}/include ${SOURCE_DIR}/include/*)
  file(GLOB_RECURSE installed RELATIVE ${prefix}/include ${prefix}/include/*)
  list(SORT expected)
  list(SORT installed)
  if(NOT expected STREQUAL installed)
    message(FATAL_ERROR "installed headers differ from include/sixdof/:\n"
                        "expected ${expected}\ninstalled ${installed}")
  endif()
  list(LENGTH installed count)
  run(out ${prefix}/${BINDIR}/sixdof --version)
  if(NOT out MATCHES "sixdof ${VERSION}")
    message(FATAL_ERROR "installed CLI: '${out}', expected 'sixdof ${VERSION}'")
  endif()
  message(STATUS "installed into ${prefix}: libsixdof, ${count} public headers, the CLI "
                 "(${out}), the CMake package")

elseif(STEP STREQUAL "downstream")
  # README's "Using it as a library" shows both files exactly (as indented code blocks).
  file(READ ${SOURCE_DIR}/README.md readme)
  foreach(file CMakeLists.txt main.cc)
    file(READ ${SOURCE_DIR}/tests/package/downstream/${file} text)
    string(REPLACE "\n" "\n    " text "    ${text}")  # indent every line but the blank ones
    string(REPLACE "\n    \n" "\n\n" text "${text}")
    string(REPLACE "\n    \n" "\n\n" text "${text}")
    string(REGEX REPLACE "\n    $" "\n" text "${text}")
    string(FIND "${readme}" "${text}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "README.md does not show tests/package/downstream/${file} as it is")
    endif()
  endforeach()
  build_against_prefix(downstream "${CONFIG}")
  run(out ${WORK_DIR}/downstream/finner_coast ${SOURCE_DIR}/problems/demo/finner_coast.toml)
  message(STATUS "finner_coast output:\n${out}")
  if(NOT out MATCHES "sixdof ${VERSION}\n")
    message(FATAL_ERROR "expected the line 'sixdof ${VERSION}' (SIXDOF_VERSION)")
  endif()
  if(NOT out MATCHES "status: completed \\(altitude\\)\n")
    message(FATAL_ERROR "expected 'status: completed (altitude)': the demo ends at the ground")
  endif()
  # The termination event is located to 1e-12 s, so the final altitude is 0 m to round-off.
  if(NOT out MATCHES "final altitude: ([^ \n]+) m\n")
    message(FATAL_ERROR "expected a line 'final altitude: <number> m'")
  endif()
  set(altitude ${CMAKE_MATCH_1})
  if(NOT altitude MATCHES "^-?[0-9.]+(e[-+]?[0-9]+)?$" OR altitude GREATER 1e-3
     OR altitude LESS -1e-3)
    message(FATAL_ERROR "final altitude ${altitude} m, expected 0 m (within 1 mm)")
  endif()

elseif(STEP STREQUAL "public_headers")
  if(EACH_HEADER)
    build_against_prefix(headers "" -DEACH_HEADER=ON)
  else()
    build_against_prefix(headers "")
  endif()

elseif(STEP STREQUAL "cleanup")
  file(REMOVE_RECURSE ${WORK_DIR})

else()
  message(FATAL_ERROR "unknown STEP '${STEP}'")
endif()
