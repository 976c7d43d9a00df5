// Golden-image check of one lesson on one backend:
//   golden NAME LESSON BACKEND GOLDEN_DIR WORK_DIR [--update] [-- LESSON_ARGS...]
// renders LESSON with --plain at 320x180 (plus LESSON_ARGS) and compares it with
// GOLDEN_DIR/NAME.png. Every backend is checked against the same golden. With --update
// it writes the golden and NAME.txt (the GL renderer it was made with) instead.
// Exit: 0 pass, 1 fail (actual and diff images written to WORK_DIR), 77 backend missing.
#include "../support/run.hpp"
#include "json.hpp"

#include <OpenImageIO/imagebufalgo.h>

#include <iostream>

namespace fs = std::filesystem;
namespace IBA = OIIO::ImageBufAlgo;

// Same Mesa, any backend or thread count: bit-identical pixels (docs/HEADLESS.md), so both
// thresholds are far above what a correct render shows and far below a wrong one.
// max: an antialiased edge pixel of a neighbouring Mesa release may move by about a
// third of the object/background contrast; a missing or misplaced object differs by
// 0.6 or more (object blue vs background in red, arrow orange vs background in blue).
constexpr float max_threshold = 0.5f;
// mean: the ghost alone (alpha 0.28, about 0.15 per channel over a few % of the image)
// moves the mean by ~0.004; one level in 255 over the whole image is 0.004.
constexpr float mean_threshold = 0.002f;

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
    std::cout << "skip: backend " << backend << " is not available here: " << run.err;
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
  OIIO::ImageBuf expected(golden.string()), got(actual.string());
  if (!expected.read() || !got.read()) {
    std::cerr << "FAIL: cannot read " << golden << " or " << actual << "\n";
    return 1;
  }
  // result.error only says that some pixel passed failthresh; the verdict is below.
  const IBA::CompareResults result = IBA::compare(got, expected, max_threshold, 0.0f);
  // As Magnum's CompareImage: where the worst pixel is, and how many are over the limit.
  std::cout << name << " on " << backend << ": max " << result.maxerror << " (limit "
            << max_threshold << ") at pixel (" << result.maxx << ", " << result.maxy
            << ") channel " << result.maxc << ", " << result.nfail << " pixel(s) over it, mean "
            << result.meanerror << " (limit " << mean_threshold << ")\n";
  if (result.maxerror <= max_threshold && result.meanerror <= mean_threshold) return 0;
  const fs::path diff = work_dir / (name + "." + backend + ".diff.png");
  OIIO::ImageBuf difference = IBA::absdiff(got, expected);
  difference = IBA::mul(difference, 4.0f);  // small differences made visible
  difference.write(diff.string());
  std::cerr << "FAIL: " << name << " differs from " << golden << "\n  golden " << info << ":\n"
            << hg::test::slurp(info) << "  this run: made with " << made_with
            << "\n  actual: " << actual << "\n  diff:   " << diff << "\n";
  return 1;
}
