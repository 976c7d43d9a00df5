# libFuzzer targets (HOMOGEN_FUZZ=ON, clang; the `fuzz` preset), each with a bounded run
# as a CTest test. A run reads corpus/<target>/ but writes only into the build folder:
# new inputs go to the scratch corpus named first, crashes to its artifact prefix.
set(HOMOGEN_FUZZ_SECONDS
    20
    CACHE STRING "How long each bounded fuzz run lasts, seconds")

# homogen_fuzzer(NAME): NAME.cpp as a fuzzer, and its bounded run.
function(homogen_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE homogen_lesson homogen_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/${name}.run)
  file(MAKE_DIRECTORY ${work}/corpus ${work}/artifacts)
  # -close_fd_mask=1: --help prints the usage to stdout on every input that has it.
  add_test(
    NAME fuzz.${name}
    COMMAND
      ${name} -max_total_time=${HOMOGEN_FUZZ_SECONDS} -timeout=5 -rss_limit_mb=2048
      -close_fd_mask=1 -print_final_stats=1 -artifact_prefix=${work}/artifacts/ ${work}/corpus
      ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
    WORKING_DIRECTORY ${work}) # the parser makes out/ where --out is not given
  math(EXPR limit "${HOMOGEN_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${limit})
endfunction()

# What each found is a case in tests/unit/test_fuzz_findings.cpp.
homogen_fuzzer(fuzz_cli)
homogen_fuzzer(fuzz_json)
