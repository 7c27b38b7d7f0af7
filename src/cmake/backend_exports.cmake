# The symbols the sixdof command exports for sixdof_backends.so (src/CMakeLists.txt): every
# symbol the module leaves undefined, as a linker dynamic list. The executable exports those it
# defines (the library's functions and variables the back ends call), nothing else: exporting
# all of its ~2800 symbols (ENABLE_EXPORTS) cost 0.3-0.5 ms of every start-up.
#   cmake -DNM=nm -DMODULE=sixdof_backends.so -DOUT=backend_exports.list -P backend_exports.cmake
# OUT is rewritten only when it changes (no relink otherwise).
execute_process(COMMAND ${NM} -D --undefined-only --format=posix ${MODULE}
                OUTPUT_VARIABLE undefined RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${NM} -D --undefined-only ${MODULE} failed (${code})")
endif()
string(REGEX MATCHALL "[^\n]+" lines "${undefined}")
set(text "{\n")
foreach(line IN LISTS lines)
  string(REGEX REPLACE " .*" "" symbol "${line}")  # posix format: "name type [value size]"
  string(REGEX REPLACE "@.*" "" symbol "${symbol}")  # versioned references of shared libraries
  string(APPEND text "  ${symbol};\n")
endforeach()
string(APPEND text "};\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
  if(old STREQUAL text)
    return()
  endif()
endif()
file(WRITE ${OUT} "${text}")
