# Fails if a lesson of the list is missing from the README's lesson table.
file(READ ${README} text)
string(REPLACE "," ";" LESSONS "${LESSONS}")
foreach(lesson IN LISTS LESSONS)
  string(FIND "${text}" "| `${lesson}` |" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "README.md has no table row for lesson ${lesson}")
  endif()
endforeach()

# The number of tests the README states is the number CTest has (HOMOGEN_TEST_COUNT, counted
# when the build was configured), so a test that vanishes (a backend not found at configure
# time, a lesson left out) is seen.
set(count $ENV{HOMOGEN_TEST_COUNT})
if(NOT text MATCHES "The whole run \\(([0-9]+) tests")
  message(FATAL_ERROR "README.md states no count: \"The whole run (N tests\" is missing")
endif()
if(NOT CMAKE_MATCH_1 EQUAL count)
  message(FATAL_ERROR "README.md says ${CMAKE_MATCH_1} tests; CTest has ${count}")
endif()
