// libFuzzer target: the JSON reader and writer (common/io/json.hpp over nlohmann/json).
//
// Any input: hg::json::parse either returns a value or throws std::runtime_error (its
// documented error); another exception or a crash is a finding. Whatever parses is
// written back: dump, parse, dump must give the same text again (a fixed point), at the
// lessons' indent and on one line.
#include "io/json.hpp"  // hg::json::parse, dump: what is fuzzed

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>  // std::runtime_error: the parser's documented error
#include <string>
#include <string_view>

namespace {

[[noreturn]] void finding(const char* what, const std::string& first,
                          const std::string& second) {
  std::fprintf(stderr, "fuzz_json: %s\n--- first\n%s\n--- second\n%s\n", what, first.c_str(),
               second.c_str());
  std::abort();
}

void check_fixed_point(const hg::json::Value& value, int indent) {
  const std::string once = hg::json::dump(value, indent);
  hg::json::Value back;
  try {
    back = hg::json::parse(once);
  } catch (const std::runtime_error& e) {
    finding("what dump wrote does not parse", once, e.what());
  }
  const std::string twice = hg::json::dump(back, indent);
  if (twice != once) finding("dump -> parse -> dump changed the text", once, twice);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hg::json::Value value;
  try {
    value = hg::json::parse(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const std::runtime_error&) {
    return 0;  // malformed input, rejected as documented
  }
  check_fixed_point(value, 2);
  check_fixed_point(value, 0);
  return 0;
}
