// A check that cannot run on this machine: no OSMesa, no private mount namespace, a GL
// backend missing. Outside CI it says why, and the test program exits 77, which CTest
// reports by name as skipped at the end of the run. In CI (CI=true), where setup.sh
// installs everything, a skip is a failure, unless tests/expected_skips.txt lists its
// key with the reason it is expected there.
#pragma once

#include <cstdlib>
#include <fstream>
#include <string>

namespace hg::test {

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// Whether tests/expected_skips.txt (HOMOGEN_EXPECTED_SKIPS names it) lists `key` as the
// first word of a line.
inline bool skip_expected(const std::string& key) {
  const char* list = std::getenv("HOMOGEN_EXPECTED_SKIPS");
  std::ifstream in(list ? list : "");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + " ", 0) == 0 || line == key) return true;
  return false;
}

// Whether a case of this program was skipped (its main() then exits 77).
inline bool& any_skipped() {
  static bool skipped = false;
  return skipped;
}

// "" where the skip may stand; else why it is a failure here.
inline std::string refuse_skip(const std::string& key, const std::string& why) {
  if (!in_ci() || skip_expected(key)) return "";
  return "in CI this must run (" + key + "): " + why +
         " (list it in tests/expected_skips.txt if that is expected there)";
}

}  // namespace hg::test

// In a doctest case: ends it as skipped, e.g. HOMOGEN_SKIP("osmesa", "no OSMesa here").
#define HOMOGEN_SKIP(key, why)                                       \
  do {                                                               \
    const std::string refused = hg::test::refuse_skip((key), (why)); \
    if (!refused.empty()) FAIL(refused);                             \
    MESSAGE("skipped (" << (key) << "): " << (why));                 \
    hg::test::any_skipped() = true;                                  \
    return;                                                          \
  } while (false)
