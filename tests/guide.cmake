# A reading guide, docs/lessons.md or its Hungarian docs/lessons.hu.md, stays true to the
# code. Run by CTest with GUIDE (the guide), SOURCE (the repository) and LESSONS (the
# list, comma-separated). Fails when:
# - a lesson of the list has no section `<a id="NN_name"></a>`, or the sections leave the
#   list's (the slides') order;
# - a link names a file that does not exist, or an anchor the guide does not have;
# - a link `[`name`](FILE#Lnn)` points at a line that does not hold the last identifier of
#   name as a whole word (the convention stated at the top of the guide);
# - a link `[erratum N](...)` (in Hungarian `[N. hiba](...)`) names an erratum that
#   SLIDE_ERRATA.md does not have;
# - a command `build/default/lessons/NN_name ...` names a lesson not in the list or an
#   option that lesson does not declare (lesson.option, .flag, .direction or .rotation in its
#   main.cpp, or a common option of common/lesson/cli.cpp), read from the sources so that no
#   lesson has to run.
cmake_minimum_required(VERSION 3.25) # IN_LIST; list(GET) keeps empty lines
file(READ ${GUIDE} guide)
get_filename_component(docs ${GUIDE} DIRECTORY)
string(REPLACE "," ";" LESSONS "${LESSONS}")
set(errors "")
macro(fail text)
  list(APPEND errors "${text}")
endmacro()

# read_lines(FILE VAR): FILE's lines as a list (";" and brackets swapped out, so that no
# line splits or merges; identifiers are untouched).
function(read_lines file var)
  file(READ ${file} text)
  string(REPLACE "\\" "/" text "${text}")
  string(REPLACE ";" "," text "${text}")
  string(REPLACE "[" "(" text "${text}")
  string(REPLACE "]" ")" text "${text}")
  string(REPLACE "\n" ";" text "${text}")
  set(${var}
      "${text}"
      PARENT_SCOPE)
endfunction()

# Every lesson's section, in the list's order.
set(previous -1)
foreach(lesson IN LISTS LESSONS)
  string(FIND "${guide}" "\n<a id=\"${lesson}\"></a>\n" at)
  if(at EQUAL -1)
    fail("no section for lesson ${lesson} (a line <a id=\"${lesson}\"></a>)")
  elseif(at LESS previous)
    fail("the section of ${lesson} is out of the slides' order")
  else()
    set(previous ${at})
  endif()
endforeach()

file(READ ${SOURCE}/docs/SLIDE_ERRATA.md errata)
string(REGEX MATCHALL "\\[[^]\n]*\\]\\([^)\n]*\\)" links "${guide}")
foreach(link IN LISTS links)
  string(REGEX REPLACE "^\\[([^]]*)\\]\\(([^)]*)\\)$" "\\1" text "${link}")
  string(REGEX REPLACE "^\\[([^]]*)\\]\\(([^)]*)\\)$" "\\2" target "${link}")
  if(target MATCHES "^https?:")
    continue()
  endif()
  set(number "")
  if(text MATCHES "^errat(um|a) ([0-9]+)$")
    set(number ${CMAKE_MATCH_2})
  elseif(text MATCHES "^([0-9]+)\\. hiba$")
    set(number ${CMAKE_MATCH_1})
  endif()
  if(NOT number STREQUAL "")
    if(NOT errata MATCHES "\n\\| ${number} \\|")
      fail("${link}: SLIDE_ERRATA.md has no erratum ${number}")
    endif()
  endif()
  if(target MATCHES "^#(.*)$")
    set(anchor "${CMAKE_MATCH_1}")
    if(NOT guide MATCHES "<a id=\"${anchor}\"></a>")
      fail("${link}: the guide has no anchor ${anchor}")
    endif()
    continue()
  endif()
  string(REGEX REPLACE "#.*$" "" path "${target}")
  get_filename_component(file ${docs}/${path} ABSOLUTE)
  if(NOT EXISTS ${file})
    fail("${link}: no file ${file}")
    continue()
  endif()
  if(NOT target MATCHES "#L([0-9]+)$")
    continue()
  endif()
  set(number ${CMAKE_MATCH_1})
  string(REGEX MATCHALL "[A-Za-z_][A-Za-z0-9_]*" names "${text}")
  if(NOT text MATCHES "^`.+`$" OR names STREQUAL "")
    fail("${link}: a link to a line names what is there, in backticks")
    continue()
  endif()
  list(GET names -1 name)
  string(MAKE_C_IDENTIFIER "${file}" key)
  if(NOT DEFINED lines_${key})
    read_lines(${file} lines_${key})
  endif()
  list(LENGTH lines_${key} count)
  if(number LESS 1 OR number GREATER count)
    fail("${link}: ${path} has ${count} lines")
    continue()
  endif()
  math(EXPR index "${number} - 1")
  list(GET lines_${key} ${index} line)
  if(NOT line MATCHES "(^|[^A-Za-z0-9_])${name}([^A-Za-z0-9_]|$)")
    fail("${link}: line ${number} of ${path} does not hold ${name}: ${line}")
  endif()
endforeach()

# The commands to try: each option must be one its lesson has.
file(READ ${SOURCE}/common/lesson/cli.cpp cli)
string(REGEX MATCHALL "\"--[a-z-]+\", \"" common_options "${cli}")
string(REGEX REPLACE "\"(--[a-z-]+)\", \"" "\\1" common_options "${common_options}")
string(REGEX MATCHALL "\nbuild/default/lessons/[^\n]*" commands "${guide}")
foreach(command IN LISTS commands)
  string(STRIP "${command}" command)
  string(REGEX REPLACE " +#.*$" "" words "${command}") # a comment after the command
  if(NOT words MATCHES "^build/default/lessons/([0-9][0-9]_[a-z_]+)( |$)")
    fail("${command}: not a lesson")
    continue()
  endif()
  set(lesson ${CMAKE_MATCH_1})
  if(NOT lesson IN_LIST LESSONS)
    fail("${command}: ${lesson} is not a lesson of the list")
    continue()
  endif()
  file(READ ${SOURCE}/lessons/${lesson}/main.cpp main)
  string(REGEX MATCHALL "lesson\\.(option|flag|direction|rotations?)\\([ \n]*\"--[a-z-]+\""
               options "${main}")
  string(REGEX REPLACE "lesson\\.(option|flag|direction|rotations?)\\([ \n]*\"(--[a-z-]+)\""
                       "\\2" options "${options}")
  string(REGEX MATCHALL "(^| )--[a-z][a-z-]*" used "${words}")
  foreach(option IN LISTS used)
    string(STRIP "${option}" option)
    if(NOT option IN_LIST options AND NOT option IN_LIST common_options)
      fail("${command}: ${lesson} has no option ${option}")
    endif()
  endforeach()
endforeach()

if(errors)
  list(JOIN errors "\n  " text)
  message(FATAL_ERROR "${GUIDE} is out of date:\n  ${text}")
endif()
