// Golden-image check of one lesson on one backend:
//   golden NAME LESSON BACKEND GOLDEN_DIR WORK_DIR [--update] [-- LESSON_ARGS...]
// renders LESSON with --plain at 320x180 (plus LESSON_ARGS) and compares it with
// GOLDEN_DIR/NAME.png. Every backend is checked against the same golden. With --update
// it writes the golden and NAME.txt (the GL renderer it was made with) instead.
// Exit: 0 pass, 1 fail (actual and diff images written to WORK_DIR), 77 backend missing
// (a failure in CI, unless tests/expected_skips.txt expects it: support/skip.hpp).
#include "../support/run.hpp"
#include "../support/skip.hpp"
#include "compare.hpp"  // hg::compare, the limits golden_max and golden_mean
#include "json.hpp"

#include <iostream>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 6) {
    std::cerr << "usage: golden NAME LESSON BACKEND GOLDEN_DIR WORK_DIR [--update] [-- ARGS]\n";
    return 2;
  }
  const std::string name = argv[1], lesson = argv[2], backend = argv[3];
  const fs::path golden_dir = argv[4], work_dir = argv[5];
  bool update = false;
  std::vector<std::string> extra;
  for (int i = 6; i < argc; ++i) {
    if (std::string(argv[i]) == "--update")
      update = true;
    else if (std::string(argv[i]) == "--")
      extra.assign(argv + i + 1, argv + argc), i = argc;
  }
  fs::create_directories(work_dir);
  const fs::path actual = work_dir / (name + "." + backend + ".png");
  const fs::path json_file = work_dir / (name + "." + backend + ".json");
  std::vector<std::string> command = {lesson,   "--backend",       backend, "--plain",
                                      "--size", "320x180",         "--out", actual.string(),
                                      "--json", json_file.string()};
  command.insert(command.end(), extra.begin(), extra.end());
  const hg::test::Run run = hg::test::run(command);
  if (run.exit_code == 5) {
    const std::string why = "backend " + backend + " is not available here: " + run.err;
    if (const std::string refused = hg::test::refuse_skip("backend-" + backend, why);
        !refused.empty()) {
      std::cerr << "FAIL: " << refused;
      return 1;
    }
    std::cout << "skip: " << why;
    return 77;
  }
  if (run.exit_code != 0) {
    std::cerr << "FAIL: " << lesson << " exited with " << run.exit_code << ": " << run.err;
    return 1;
  }
  const hg::json::Value renderer = hg::json::parse(hg::test::slurp(json_file)).at("renderer");
  const std::string made_with = renderer.at("gl_renderer").get<std::string>() + " | " +
                                renderer.at("gl_version").get<std::string>();
  const fs::path golden = golden_dir / (name + ".png");
  const fs::path info = golden_dir / (name + ".txt");
  if (update) {
    fs::copy_file(actual, golden, fs::copy_options::overwrite_existing);
    std::string args;
    for (const std::string& a : extra) args += " " + a;
    std::ofstream(info) << "lesson " << fs::path(lesson).filename().string()
                        << "\nargs --plain --size 320x180" << args << "\nmade with "
                        << made_with << " (backend " << backend << ")\n";
    std::cout << "updated " << golden << "\n";
    return 0;
  }
  if (!fs::exists(golden)) {
    std::cerr << "FAIL: no golden " << golden
              << " (make one with: cmake --build --preset debug --target update-goldens)\n";
    return 1;
  }
  OIIO::ImageBuf expected, got;
  try {
    expected = hg::read_image(golden), got = hg::read_image(actual);
  } catch (const std::runtime_error& e) {
    std::cerr << "FAIL: " << e.what() << "\n";
    return 1;
  }
  if (!hg::same_shape(got, expected)) {
    std::cerr << "FAIL: " << actual << " and " << golden << " differ in size or channels\n";
    return 1;
  }
  const hg::Difference d = hg::compare(got, expected, hg::golden_max);
  // As Magnum's CompareImage: where the worst pixel is, and how many are over the limit.
  std::cout << name << " on " << backend << ": max " << d.max << " (limit " << hg::golden_max
            << ") at pixel (" << d.max_x << ", " << d.max_y << ") channel " << d.max_channel
            << ", " << d.over << " pixel(s) over it, mean " << d.mean << " (limit "
            << hg::golden_mean << ")\n";
  if (hg::within(d, hg::golden_max, hg::golden_mean)) return 0;
  const fs::path diff = work_dir / (name + "." + backend + ".diff.png");
  hg::difference_image(got, expected).write(diff.string());
  std::cerr << "FAIL: " << name << " differs from " << golden << "\n  golden " << info << ":\n"
            << hg::test::slurp(info) << "  this run: made with " << made_with
            << "\n  actual: " << actual << "\n  diff:   " << diff << "\n";
  return 1;
}
