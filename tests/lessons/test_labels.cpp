// Labels never collide: for option sets that once put text on text, every piece of text a
// frame draws (title, formula, headings, labels: the JSON's "text" boxes) is clear of every
// other, and no label reaches into the caption band.
#include "../support/lesson.hpp"
#include "captions.hpp"  // hg::TextBox

#include <cmath>

using namespace hg::test;

namespace {

std::vector<hg::TextBox> boxes(const hg::json::Value& frame) {
  std::vector<hg::TextBox> out;
  for (const hg::json::Value& t : frame.at("text")) {
    const hg::json::Value& b = t.at("box");
    out.push_back({t.at("kind").get<std::string>(), t.at("text").get<std::string>(),
                   b.at(0).get<int>(), b.at(1).get<int>(), b.at(2).get<int>(),
                   b.at(3).get<int>()});
  }
  return out;
}

}  // namespace

TEST_CASE("labels: no two pieces of text overlap, and no label enters the caption band") {
  const int width = 640, height = 360;
  const int band = int(std::lround(110.0 * height / 720));  // common/layout.cpp
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"00_pipeline", {"--lang", "hu"}},
      {"00_pipeline", {"--point", "-1,-1,1", "--frames", "5"}},
      {"01_translation", {}},
      {"01_translation", {"--t", "0.3,0,0"}},
      {"01_translation", {"--t", "-3,2,3", "--lang", "hu"}},
      {"02_rotation", {"--axis", "x", "--phi", "-120", "--lang", "hu"}},
      {"02_rotation", {"--pivot", "1.8,1,0", "--axis", "z", "--lang", "hu"}},
      {"03_scaling", {"--s", "1.8,1,1", "--frame", "1,1,0", "--lang", "hu"}},
      {"03_scaling", {"--s", "5,5,5", "--frames", "3"}},
      {"04_shear", {}},
      {"04_shear", {"--shear", "yx", "--lang", "hu"}},
      {"04_shear", {"--shear", "zy", "--s", "3"}},
      {"04_shear", {"--t", "0.5", "--lang", "hu"}},
      {"05_composition", {"--lang", "hu", "--frames", "4"}},
      {"05_composition", {"--order", "SRT,RST", "--t", "0,0,0.5", "--phi", "-40"}},
      {"06_rigid_normals", {"--lang", "hu", "--s", "-2,0.5,1", "--frames", "3"}},
      {"07_projection", {}},
      {"07_projection", {"--fovy", "150"}},
      {"07_projection", {"--mode", "stereo", "--lang", "hu"}},
      {"07_projection", {"--frustum", "-0.3,0.9,-0.4,0.5"}},
      {"08_gimbal_lock", {"--frames", "12"}},
      {"08_gimbal_lock", {"--p", "0", "--lang", "hu"}},
      {"09_decomposition", {"--shear", "yx", "--lang", "hu"}},
      {"09_decomposition", {"--s", "1.2,-0.8,1", "--frames", "3"}},
      {"10_axis_angle", {"--lang", "hu"}},
      {"10_axis_angle", {"--axis", "0,0,1", "--phi", "-90", "--frames", "3"}},
      {"11_quaternion", {"--frames", "3"}},
      {"11_quaternion",
       {"--axis", "-1,2,-3", "--phi", "-250", "--p", "0.5,-2,1", "--lang", "hu"}},
      {"12_slerp", {}},
      {"12_slerp", {"--keys", "0,1,0,0/1,0,0,90/0,0,1,120/0,1,0,200"}},
      {"13_rotate_to", {"--frames", "3", "--lang", "hu"}},
      {"13_rotate_to", {"--s", "0,1,0", "--t", "0,-2,0"}},
      {"14_skinning", {"--lang", "hu"}},
      {"14_skinning", {"--bend", "150", "--twist", "180", "--frames", "3"}},
  };
  for (const auto& [lesson, args] : cases) {
    TempDir dir;
    std::vector<std::string> command = {hg::test::lesson(lesson),
                                        "--size",
                                        std::to_string(width) + "x" + std::to_string(height),
                                        "--out",
                                        (dir.path / "x.png").string(),
                                        "--json",
                                        (dir.path / "x.json").string()};
    command.insert(command.end(), args.begin(), args.end());
    const Run r = run(command);
    std::string shown;
    for (const std::string& a : args) shown += " " + a;
    INFO(lesson << shown);
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const hg::json::Value doc = hg::json::parse(slurp(dir.path / "x.json"));
    for (const hg::json::Value& frame : doc.at("frames")) {
      const std::vector<hg::TextBox> text = boxes(frame);
      CHECK(text.size() >= 2);  // at least the title and the formula
      for (size_t i = 0; i < text.size(); ++i) {
        if (text[i].kind == "label")
          CHECK_MESSAGE(text[i].y >= band, "frame " << frame.at("index").get<int>() << ": \""
                                                    << text[i].text << "\" in the band");
        for (size_t j = i + 1; j < text.size(); ++j)
          CHECK_MESSAGE(!text[i].overlaps(text[j]),
                        "frame " << frame.at("index").get<int>() << ": \"" << text[i].text
                                 << "\" overlaps \"" << text[j].text << "\"");
      }
    }
  }
}
