# Every C++ file git tracks is in the house style (.clang-format) as clang-format-14
# writes it; hand-aligned matrices sit in "clang-format off" blocks. Every CMake file is
# as cmake-format writes it (.cmake-format.py). Run by CTest with SOURCE (the
# repository), CLANG_FORMAT and CMAKE_FORMAT (the programs; empty if not found).
if(NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format-14 not found: ./setup.sh --install-only installs it")
endif()
if(NOT CMAKE_FORMAT)
  message(FATAL_ERROR "cmake-format not found: ./setup.sh --install-only installs it")
endif()
execute_process(
  COMMAND git ls-files -- "*.cpp" "*.hpp"
  WORKING_DIRECTORY ${SOURCE}
  OUTPUT_VARIABLE files
  RESULT_VARIABLE git_failed)
if(git_failed)
  message(FATAL_ERROR "git ls-files failed in ${SOURCE}: the check needs the git checkout")
endif()
string(STRIP "${files}" files)
string(REPLACE "\n" ";" files "${files}")
execute_process(
  COMMAND ${CLANG_FORMAT} --dry-run -Werror ${files}
  WORKING_DIRECTORY ${SOURCE}
  RESULT_VARIABLE unformatted
  ERROR_VARIABLE said)
if(unformatted)
  message(FATAL_ERROR "${said}\nnot in the house style: run clang-format-14 -i on the files "
                      "named above")
endif()

execute_process(
  COMMAND git ls-files -- CMakeLists.txt "*/CMakeLists.txt" "*.cmake"
  WORKING_DIRECTORY ${SOURCE}
  OUTPUT_VARIABLE listfiles)
string(STRIP "${listfiles}" listfiles)
string(REPLACE "\n" ";" listfiles "${listfiles}")
execute_process(
  COMMAND ${CMAKE_FORMAT} --check ${listfiles}
  WORKING_DIRECTORY ${SOURCE}
  RESULT_VARIABLE unformatted
  ERROR_VARIABLE said
  OUTPUT_VARIABLE said_out)
if(unformatted)
  message(FATAL_ERROR "${said}${said_out}\nnot in the house style: run cmake-format -i on the "
                      "CMake files named above")
endif()

# Every C++ file opens with a one-line comment saying what it is; no CMake line is longer
# than the C++ column limit (cmake-format keeps comments as written, so this checks them).
foreach(file IN LISTS files)
  file(STRINGS ${SOURCE}/${file} first LIMIT_COUNT 1)
  if(NOT first MATCHES "^// ")
    list(APPEND faults "${file}: does not open with a one-line // comment")
  endif()
endforeach()
foreach(file IN LISTS listfiles)
  file(READ ${SOURCE}/${file} text)
  string(REGEX REPLACE "[][;\\]" "." text "${text}") # one character each, no list syntax
  string(REPLACE "\n" ";" lines "${text}")
  foreach(line IN LISTS lines)
    string(LENGTH "${line}" length)
    if(length GREATER 96)
      list(APPEND faults "${file}: a line of ${length} columns, over 96: ${line}")
    endif()
  endforeach()
endforeach()
if(faults)
  list(JOIN faults "\n" faults)
  message(FATAL_ERROR "${faults}")
endif()
