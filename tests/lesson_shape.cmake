# Every lesson is of slide length and names what it labels: run by CTest with SOURCE (the
# repository), LESSONS (comma-separated), LIMIT (lines) and LONGER (NN_name=lines,...: the
# lessons not yet at LIMIT, each held to its length now, so that none grows). Fails when a
# lessons/NN_name/main.cpp is over its limit, or when one of its label calls places it by a
# numeric literal: an offset added to the anchor (`p + glm::dvec3(0, 0.3, 0)`), a fudge
# factor on it (`1.12 * tip`; 0.5, a midpoint, is the slide's), or an anchor that is
# nothing but numbers (`{-1, 1.1, -1}`). The library places labels (View::label); a
# lesson passes the point the label names.
cmake_minimum_required(VERSION 3.25)
string(REPLACE "," ";" LESSONS "${LESSONS}")
string(REPLACE "," ";" LONGER "${LONGER}")
set(errors "")
set(number "[0-9]+\\.[0-9]*|[0-9]*\\.[0-9]+|[0-9]+")
foreach(lesson IN LISTS LESSONS)
  set(file ${SOURCE}/lessons/${lesson}/main.cpp)
  file(READ ${file} text)
  string(REGEX MATCHALL "\n" ends "${text}")
  list(LENGTH ends count)
  set(limit ${LIMIT})
  foreach(entry IN LISTS LONGER)
    if(entry MATCHES "^${lesson}=([0-9]+)$")
      set(limit ${CMAKE_MATCH_1})
      if(count LESS_EQUAL LIMIT)
        list(APPEND errors "lessons/${lesson}/main.cpp: ${count} lines, now within ${LIMIT}: "
             "take it off LONGER (tests/CMakeLists.txt)")
      endif()
    endif()
  endforeach()
  if(count GREATER limit)
    list(APPEND errors "lessons/${lesson}/main.cpp: ${count} lines, over ${limit}")
  endif()
  string(REGEX REPLACE "//[^\n]*" "" text "${text}") # comments
  string(REGEX REPLACE "\"([^\"\\\\]|\\\\.)*\"" "\"\"" text "${text}") # string literals
  string(REGEX MATCHALL "\\.label\\([^;]*;" calls "${text}")
  foreach(call IN LISTS calls)
    string(REGEX REPLACE "[ \n]+" " " shown "${call}")
    set(factor "") # the first factor that is not 0.5
    string(REGEX MATCHALL "(${number}) *\\*|\\* *(${number})" products "${call}")
    foreach(product IN LISTS products)
      string(REGEX REPLACE "[* ]" "" value "${product}")
      if(NOT value MATCHES "^0?\\.50*$" AND factor STREQUAL "")
        set(factor ${value})
      endif()
    endforeach()
    if(call MATCHES "[-+] *(glm::)?dvec3\\( *(${number}) *(, *-?(${number}) *)*\\)")
      list(APPEND errors "lessons/${lesson}/main.cpp: a literal offset in ${shown}")
    elseif(NOT factor STREQUAL "")
      list(APPEND errors "lessons/${lesson}/main.cpp: a literal factor ${factor} in ${shown}")
    elseif(call MATCHES "^\\.label\\( *\\{ *-?(${number}) *(, *-?(${number}) *)*\\}")
      list(APPEND errors "lessons/${lesson}/main.cpp: a label at literal numbers in ${shown}")
    endif()
  endforeach()
endforeach()
if(errors)
  list(JOIN errors "\n" errors)
  message(FATAL_ERROR "${errors}")
endif()
