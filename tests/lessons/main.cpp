// The lesson tests' main(): doctest's, with skips exiting 77 (support/skip.hpp).
#include "../support/doctest_main.hpp"
