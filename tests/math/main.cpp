// main.cpp: doctest's main() for the math tests (tests/math/*.cpp, target math_tests).
// The other files hold the test cases, one behaviour each, grouped by slide section.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
