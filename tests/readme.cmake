# Fails if a lesson of the list is missing from the README's lesson table.
file(READ ${README} text)
string(REPLACE "," ";" LESSONS "${LESSONS}")
foreach(lesson IN LISTS LESSONS)
  string(FIND "${text}" "| `${lesson}` |" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "README.md has no table row for lesson ${lesson}")
  endif()
endforeach()
