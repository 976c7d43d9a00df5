# Every C++ file git tracks is in the house style (.clang-format) as clang-format-14
# writes it; hand-aligned matrices sit in "clang-format off" blocks. Run by CTest with
# SOURCE (the repository) and CLANG_FORMAT (the program; empty if not found).
if(NOT CLANG_FORMAT)
  message(FATAL_ERROR "clang-format-14 not found: ./setup.sh --install-only installs it")
endif()
execute_process(COMMAND git ls-files -- "*.cpp" "*.hpp" WORKING_DIRECTORY ${SOURCE}
                OUTPUT_VARIABLE files RESULT_VARIABLE git_failed)
if(git_failed)
  message(FATAL_ERROR "git ls-files failed in ${SOURCE}: the check needs the git checkout")
endif()
string(STRIP "${files}" files)
string(REPLACE "\n" ";" files "${files}")
execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${files} WORKING_DIRECTORY ${SOURCE}
                RESULT_VARIABLE unformatted ERROR_VARIABLE said)
if(unformatted)
  message(FATAL_ERROR "${said}\nnot in the house style: run clang-format-14 -i on the files "
                      "named above")
endif()
