# ctest package.public_headers: the installed public headers need nothing but the installed
# tree and the package's dependencies (no header of src/, nothing of the build tree):
#  - every header, alone in a translation unit, is preprocessed (-E): all its includes resolve;
#  - one translation unit including every header compiles (-fsyntax-only): no declaration is
#    missing that only a private header would provide.
# With -DEACH_HEADER=ON every header is instead compiled on its own (-fsyntax-only), which also
# proves each self-contained (order of includes, standard headers), at about 1.5 s of CPU per
# header (ctest's package.public_headers does this with -DSIXDOF_PACKAGE_TEST_EACH_HEADER=ON).
cmake_minimum_required(VERSION 3.25)
project(sixdof_header_check LANGUAGES CXX)

option(EACH_HEADER "compile every public header on its own (slow)" OFF)

find_package(sixdof 0.2 REQUIRED)

get_target_property(include_dirs sixdof::sixdof INTERFACE_INCLUDE_DIRECTORIES)
list(LENGTH include_dirs n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "sixdof::sixdof has include directories '${include_dirs}', expected one")
endif()
file(GLOB_RECURSE headers RELATIVE ${include_dirs} ${include_dirs}/*)
if(NOT headers)
  message(FATAL_ERROR "no headers under ${include_dirs}")
endif()
set(sources)
set(all "")
foreach(header IN LISTS headers)
  if(NOT header MATCHES "^sixdof/.*\\.h$")
    message(FATAL_ERROR "${include_dirs}/${header}: not a public header (include/sixdof/*.h)")
  endif()
  string(MAKE_C_IDENTIFIER ${header} name)
  set(source ${CMAKE_CURRENT_BINARY_DIR}/tu/${name}.cc)
  file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n#include <${header}>\n")
  list(APPEND sources ${source})
  string(APPEND all "#include <${header}>\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cc CONTENT "${all}")
list(LENGTH sources count)
message(STATUS "public headers: ${count}")

add_library(each_header OBJECT ${sources})
target_link_libraries(each_header PRIVATE sixdof::sixdof)
if(EACH_HEADER)
  target_compile_options(each_header PRIVATE -fsyntax-only)
else()
  target_compile_options(each_header PRIVATE -E)  # the .o is the preprocessed text
  add_library(all_headers OBJECT ${CMAKE_CURRENT_BINARY_DIR}/all_headers.cc)
  target_link_libraries(all_headers PRIVATE sixdof::sixdof)
  target_compile_options(all_headers PRIVATE -fsyntax-only)
endif()
