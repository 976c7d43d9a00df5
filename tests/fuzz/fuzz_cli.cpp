// libFuzzer target: the command line every lesson speaks (common/lesson/cli.hpp).
//
// The input is an argv after the program name: one argument per line, or per NUL byte
// when the input holds one, so that an argument can also carry a newline. The options
// bound are a lesson's kinds (a number, an int, a vector, a fixed list, a choice, a flag,
// an option with its own syntax) next to the common ones. A finding is anything but a
// clean parse or an hg::UsageError: another exception, a crash, a hang, a value outside
// its range, or an error message of more than one line (docs/LESSON_CONTRACT.md: "the
// error is one line on stderr").
#include "base/error.hpp"  // hg::UsageError: the only error the parser may throw
#include "lesson/cli.hpp"  // hg::CommandLine, hg::parse_*: what is fuzzed

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr size_t max_arguments = 64;  // more only slows an iteration, finds nothing new

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_cli: %s\n", what.c_str());
  std::abort();
}

// The promise of docs/LESSON_CONTRACT.md.
void check_usage_error(const hg::UsageError& e) {
  const std::string what = e.what();
  if (what.empty()) finding("an empty error message");
  if (what.find('\n') != std::string::npos)
    finding("an error message of more than one line: " + what);
}

void check_in(double x, hg::Range range, const char* name) {
  if (!(x >= range.lo && x <= range.hi)) finding(std::string(name) + " parsed out of range");
}

std::vector<std::string> arguments(std::string_view input) {
  const char separator = input.find('\0') == std::string_view::npos ? '\n' : '\0';
  std::vector<std::string> args;
  for (size_t start = 0; start < input.size() && args.size() < max_arguments;) {
    const size_t end = std::min(input.find(separator, start), input.size());
    args.emplace_back(input.substr(start, end - start));
    start = end + 1;
  }
  return args;
}

// The free parsers straight on one argument, with ranges a lesson uses.
void parse_alone(std::string_view text) {
  const hg::Range angle{-720, 720};
  try {
    check_in(hg::parse_number(text, "--s", angle), angle, "parse_number");
  } catch (const hg::UsageError& e) {
    check_usage_error(e);
  }
  try {
    check_in(hg::parse_int(text, "--frames", {1, 600}), {1, 600}, "parse_int");
  } catch (const hg::UsageError& e) {
    check_usage_error(e);
  }
  try {
    const glm::dvec3 v = hg::parse_vec3(text, "--t", {-5, 5});
    for (int i = 0; i < 3; ++i) check_in(v[i], {-5, 5}, "parse_vec3");
  } catch (const hg::UsageError& e) {
    check_usage_error(e);
  }
  try {
    if (hg::parse_list(text, "--frustum", 4, {-10, 10}).size() != 4)
      finding("parse_list returned the wrong count");
  } catch (const hg::UsageError& e) {
    check_usage_error(e);
  }
  try {
    const glm::ivec2 size = hg::parse_size(text, "--size");
    check_in(size.x, {16, 16384}, "parse_size");
    check_in(size.y, {16, 16384}, "parse_size");
  } catch (const hg::UsageError& e) {
    check_usage_error(e);
  }
  try {
    hg::parse_choice(text, "--mode", {"ortho", "perspective", "both"});
  } catch (const hg::UsageError& e) {
    check_usage_error(e);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<std::string> args =
      arguments(std::string_view(reinterpret_cast<const char*>(data), size));

  // A lesson's options, with defaults and ranges like 07_projection's and 12_slerp's.
  const hg::Range fovy_range{1, 179}, t_range{-5, 5}, frustum_range{-10, 10};
  const hg::Range angle_range{-720, 720};     // degrees, as 12_slerp reads its keys
  double fovy = 60;                           // degrees
  int steps = 3;                              // a whole number with a range
  glm::dvec3 t{1, 0.5, 0};                    // a vector
  std::vector<double> frustum{-1, 1, -1, 1};  // L,R,B,T
  std::string mode = "both";
  bool wire = false;
  std::vector<std::vector<double>> keys;  // "x,y,z,DEG/x,y,z,DEG/..." like 12_slerp --keys
  hg::CommandLine cli("00_fuzz", "the command line under a fuzzer");
  cli.option("--fovy", "DEG", "vertical view angle", fovy, fovy_range);
  cli.option("--steps", "N", "steps", steps, {1, 100});
  cli.option("--t", "X,Y,Z", "the translation", t, t_range);
  cli.option("--frustum", "L,R,B,T", "an asymmetric frustum", frustum, frustum_range);
  cli.option("--mode", "which projection", mode, {"ortho", "perspective", "both"});
  cli.flag("--wire", "wireframe", wire);
  cli.option("--keys", "K/K/K/...", "orientation keys",
             [&keys, angle_range](std::string_view text) {
               keys.clear();
               for (size_t start = 0; start <= text.size();) {
                 const size_t end = std::min(text.find('/', start), text.size());
                 keys.push_back(
                     hg::parse_list(text.substr(start, end - start), "--keys", 4, angle_range));
                 start = end + 1;
               }
               if (keys.size() < 3) throw hg::UsageError("--keys: needs 3 or more keys");
             });

  std::vector<const char*> argv{"00_fuzz"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    const hg::CommonOptions common = cli.parse(int(argv.size()), argv.data());
    if (!common.help && !common.about && !common.diagnose) {  // all end the run at once
      check_in(common.width, {16, 16384}, "--size");
      check_in(common.height, {16, 16384}, "--size");
      check_in(common.frames, {1, 600}, "--frames");
      check_in(common.fps, {1, 100}, "--fps");
      check_in(common.samples, {0, 64}, "--samples");
      if (common.out.extension() != ".png") finding("--out accepted without .png");
    }
    check_in(fovy, fovy_range, "--fovy");
    check_in(steps, {1, 100}, "--steps");
    for (int i = 0; i < 3; ++i) check_in(t[i], t_range, "--t");
    for (double x : frustum) check_in(x, frustum_range, "--frustum");
    if (mode != "ortho" && mode != "perspective" && mode != "both") finding("--mode " + mode);
  } catch (const hg::UsageError& e) {
    check_usage_error(e);
  }
  if (!args.empty()) parse_alone(args.back());
  return 0;
}
