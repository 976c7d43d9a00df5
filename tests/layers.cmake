# common/'s layers hold (common/CMakeLists.txt). Run by CTest with SOURCE (the
# repository), BUILD (the build tree) and LAYERS (bottom up, comma-separated). Fails when:
# - a file of common/LAYER/ includes "OTHER/..." of a layer above LAYER, or reaches out
#   with "../" (read from the sources, so that a header no file of its layer includes is
#   checked too);
# - the build of tests/layers/up.cpp, a draw/ file that includes lesson/cli.hpp, does not
#   fail for want of that header (the include roots are what rejects it), or the build of
#   tests/layers/down.cpp, a draw/ file including every layer below, does not succeed.
cmake_minimum_required(VERSION 3.25)
string(REPLACE "," ";" LAYERS "${LAYERS}")
set(errors "")

foreach(layer IN LISTS LAYERS)
  list(FIND LAYERS ${layer} rank)
  file(GLOB files ${SOURCE}/common/${layer}/*.hpp ${SOURCE}/common/${layer}/*.cpp)
  foreach(file IN LISTS files)
    file(STRINGS ${file} includes REGEX "^#include \"")
    file(RELATIVE_PATH name ${SOURCE} ${file})
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^#include \"([^\"]*)\".*" "\\1" header "${line}")
      if(header MATCHES "^\\.\\./|/\\.\\./")
        list(APPEND errors "${name}: #include \"${header}\" reaches out of its layer with ../")
      elseif(header MATCHES "^([a-z]+)/")
        list(FIND LAYERS ${CMAKE_MATCH_1} other)
        if(other GREATER rank)
          list(APPEND errors
               "${name}: #include \"${header}\": ${CMAKE_MATCH_1}/ is above ${layer}/")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

execute_process(
  COMMAND ${CMAKE_COMMAND} --build ${BUILD} --target layers_up
  RESULT_VARIABLE up_failed
  OUTPUT_VARIABLE up_said
  ERROR_VARIABLE up_said)
if(NOT up_failed)
  list(APPEND errors "tests/layers/up.cpp built: draw/ can include lesson/cli.hpp")
elseif(NOT up_said MATCHES "lesson/cli\\.hpp(: No such file|' file not found)") # gcc, clang
  list(APPEND errors
       "tests/layers/up.cpp failed for another reason than the include:\n${up_said}")
endif()
execute_process(
  COMMAND ${CMAKE_COMMAND} --build ${BUILD} --target layers_down
  RESULT_VARIABLE down_failed
  OUTPUT_VARIABLE down_said
  ERROR_VARIABLE down_said)
if(down_failed)
  list(APPEND errors "tests/layers/down.cpp did not build:\n${down_said}")
endif()

if(errors)
  list(JOIN errors "\n" errors)
  message(FATAL_ERROR "${errors}")
endif()
