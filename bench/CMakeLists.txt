# bench: milliseconds per frame stage (not a test; run it by hand).
add_executable(bench bench.cpp)
target_link_libraries(bench PRIVATE homogen_common homogen_warnings)
