// homogen-compare: the golden tests' image comparison (common/io/compare.hpp) as a program, so
// a course or another project can check a lesson's picture in its own CI.
//   homogen-compare [--max N] [--mean X] [--diff OUT.png] [--side-by-side OUT.png] A.png B.png
// Exit: 0 within both limits, 1 the images differ, 2 bad usage, 3 a file cannot be read
// (missing, not a PNG, truncated) or written (README, "Checking a picture in another CI").
#include "base/error.hpp"  // hg::UsageError, hg::OutputError
#include "io/compare.hpp"  // hg::compare, hg::golden_max, hg::golden_mean
#include "io/output.hpp"   // hg::Outputs: the diff image written whole or not at all
#include "lesson/cli.hpp"  // hg::parse_number

#include <algorithm>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr const char* program = "homogen-compare";

void print_help() {
  std::cout
      << "usage: homogen-compare [--max N] [--mean X] [--diff OUT.png] "
         "[--side-by-side OUT.png] A.png B.png\n"
      << "Compares two PNG images channel by channel, values in [0, 1], as homogen's\n"
      << "golden tests do; prints the largest difference, where it is, how many\n"
      << "pixels are over --max, and the mean. It reads PNG only: another format\n"
      << "(JPEG, BMP, ...) is refused, exit 3.\n"
      << "  --max N         largest |A - B| in any channel of any pixel, in [0, 1]"
      << " (default " << hg::golden_max << ")\n"
      << "  --mean X        largest mean |A - B|, in [0, 1] (default " << hg::golden_mean
      << ")\n"
      << "  --diff OUT.png  when they differ, write |A - B| x 4 there (whole or not at all)\n"
      << "  --side-by-side OUT.png\n"
      << "                  when they differ, write A | B | |A - B| x 4 there, side by side\n"
      << "  --help          print this help\n"
      << "Exit: 0 within both limits, 1 they differ (in size, channels or pixels),\n"
      << "2 bad usage, 3 a file cannot be read (missing, not a PNG, truncated) or written.\n";
}

struct Options {
  double max = hg::golden_max, mean = hg::golden_mean;
  std::optional<fs::path> diff, side_by_side;
  std::vector<fs::path> images;  // A and B
};

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return fs::equivalent(a, b, error) ||
         fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--max" || arg == "--mean" || arg == "--diff" || arg == "--side-by-side") {
      if (!has_value) throw hg::UsageError(arg + " needs a value");
      const std::string value = argv[++i];
      if (arg == "--max") o.max = hg::parse_number(value, arg, {0, 1});
      if (arg == "--mean") o.mean = hg::parse_number(value, arg, {0, 1});
      if (arg == "--diff") o.diff = value;
      if (arg == "--side-by-side") o.side_by_side = value;
    } else if (arg.size() > 1 && arg[0] == '-') {
      throw hg::UsageError("unknown option " + arg + " (see --help)");
    } else {
      o.images.push_back(arg);
    }
  }
  if (o.images.size() != 2) throw hg::UsageError("needs two images, A.png B.png (see --help)");
  for (const auto& [option, output] :
       {std::pair{"--diff", o.diff}, {"--side-by-side", o.side_by_side}}) {
    if (!output) continue;
    const std::string name = option;
    if (output->extension() != ".png")
      throw hg::UsageError(name + ": \"" + output->string() + "\" must end in .png");
    for (const fs::path& image : o.images)
      if (same_file(*output, image))
        throw hg::UsageError(name + ": \"" + output->string() + "\" is one of the images");
  }
  if (o.diff && o.side_by_side && same_file(*o.diff, *o.side_by_side))
    throw hg::UsageError("--diff and --side-by-side name the same file");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--help") return print_help(), 0;
  hg::signals::install(program);  // an interrupt removes the diff's temporary
  try {
    const Options o = parse(argc, argv);
    OIIO::ImageBuf a, b;
    try {
      a = hg::read_image(o.images[0]), b = hg::read_image(o.images[1]);
    } catch (const std::runtime_error& e) {
      throw hg::OutputError(e.what());  // exit 3: a file cannot be read
    }
    std::optional<hg::Outputs> outputs;  // checked before any work, like a lesson's
    hg::OutputPlan plan;
    if (o.diff) plan.files.push_back({"--diff", *o.diff});
    if (o.side_by_side) plan.files.push_back({"--side-by-side", *o.side_by_side});
    if (!plan.files.empty()) outputs.emplace(plan);
    if (!hg::same_shape(a, b)) {
      const auto shape = [](const OIIO::ImageBuf& image) {
        const OIIO::ImageSpec& s = image.spec();
        return std::to_string(s.width) + "x" + std::to_string(s.height) + ", " +
               std::to_string(s.nchannels) + " channels";
      };
      std::cerr << program << ": " << o.images[0].string() << " (" << shape(a) << ") and "
                << o.images[1].string() << " (" << shape(b) << ") differ in shape\n";
      return 1;
    }
    const hg::Difference d = hg::compare(a, b, o.max);
    std::cout << "max " << d.max << " (limit " << o.max << ") at pixel (" << d.max_x << ", "
              << d.max_y << ") channel " << d.max_channel << ", " << d.over
              << " pixel(s) over it, mean " << d.mean << " (limit " << o.mean << ")\n";
    if (hg::within(d, o.max, o.mean)) return 0;
    if (outputs) {
      const hg::Image difference = hg::difference_image(a, b);
      if (o.diff) outputs->write_png(*o.diff, difference);
      if (o.side_by_side) {
        const hg::Image parts[] = {hg::to_image(a), hg::to_image(b), difference};
        const int w = difference.width, h = difference.height;
        hg::Image side(3 * w, h);
        for (int y = 0; y < h; ++y)
          for (int p = 0; p < 3; ++p)
            std::copy(parts[p].at(0, y), parts[p].at(0, y) + 3 * w, side.at(p * w, y));
        outputs->write_png(*o.side_by_side, side);
      }
      outputs->commit();
    }
    std::cerr << program << ": " << o.images[0].string() << " and " << o.images[1].string()
              << " differ" << (o.diff ? " (diff: " + o.diff->string() + ")" : "") << "\n";
    return 1;
  } catch (const hg::Error& e) {
    std::cerr << program << ": " << hg::one_line(e.what()) << "\n";
    return static_cast<int>(e.code);
  }
}
