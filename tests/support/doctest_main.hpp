// The main() of each doctest program: doctest's, except that a run where a case was
// skipped (skip.hpp) and none failed exits 77, CTest's "skipped".
#pragma once

#define DOCTEST_CONFIG_IMPLEMENT
#include "skip.hpp"

#include <doctest/doctest.h>

int main(int argc, char** argv) {
  doctest::Context context(argc, argv);
  const int failed = context.run();
  if (failed || context.shouldExit()) return failed;
  return hg::test::any_skipped() ? 77 : 0;
}
