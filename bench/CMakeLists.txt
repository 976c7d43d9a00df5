# bench: whole lesson runs against the reference program, and milliseconds per frame
# stage (not a test; run it by hand: docs/performance.md).
add_executable(bench bench.cpp)
target_link_libraries(bench PRIVATE homogen_lesson homogen_warnings)
add_dependencies(bench homogen-encoders)
