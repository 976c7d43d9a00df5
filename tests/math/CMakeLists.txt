# math_tests: the slides' formulas (common/math/slides.hpp) checked without GL, one behaviour
# per test case; the errata of docs/SLIDE_ERRATA.md each have a regression test.

add_executable(
  math_tests
  main.cpp
  test_basic.cpp
  test_rigid_normals.cpp
  test_projection.cpp
  test_euler.cpp
  test_axis_decomposition.cpp
  test_quaternion.cpp
  test_blending.cpp
  test_errata.cpp)
target_link_libraries(math_tests PRIVATE homogen_math doctest::doctest homogen_warnings)
add_test(NAME math COMMAND math_tests)
set_tests_properties(math PROPERTIES LABELS math)
# A run that selects no case fails (doctest exits 0 then): see tests/CMakeLists.txt.
set_tests_properties(math PROPERTIES FAIL_REGULAR_EXPRESSION "test cases: +0 \\|")
