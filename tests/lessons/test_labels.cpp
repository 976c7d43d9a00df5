// Labels never collide: for option sets that once put text on text, every piece of text a
// frame draws (title, formula, headings, labels, the panel's lines and entries: the JSON's
// "text" boxes) is clear of every other, two labels keep a gap that reads as two (not "S"
// beside "p" read as "S p"), no label reaches into the caption band, and no
// label lies on a drawn object (the JSON's "on_objects": the label's pixels that the
// renderer's stencil marks as an object's). The
// same at every shape of image ("sizes: ..."), and the panel's entries are the matrices'.
#include "../support/lesson.hpp"
#include "../support/panel.hpp"  // boxes, entries_after, captioned
#include "draw/captions.hpp"     // hg::TextBox, hg::format_entry

#include <algorithm>
#include <cmath>
#include <memory>

using namespace hg::test;

namespace {

// What is wrong with a frame's text on a width x height image: a box outside the image, or
// two boxes that overlap; empty when nothing is.
std::vector<std::string> text_faults(const hg::json::Value& frame, int width, int height) {
  std::vector<std::string> faults;
  const std::vector<hg::TextBox> text = boxes(frame);
  for (size_t i = 0; i < text.size(); ++i) {
    const hg::TextBox& a = text[i];
    if (a.x < 0 || a.y < 0 || a.x + a.width > width || a.y + a.height > height)
      faults.push_back(a.kind + " \"" + a.text + "\" leaves the image");
    for (size_t j = i + 1; j < text.size(); ++j)
      if (a.overlaps(text[j]))
        faults.push_back(a.kind + " \"" + a.text + "\" overlaps " + text[j].kind + " \"" +
                         text[j].text + "\"");
  }
  return faults;
}

// How far apart two boxes are: the wider of the gaps between them across and down (0 where
// they touch or overlap).
int gap(const hg::TextBox& a, const hg::TextBox& b) {
  const int across = std::max(b.x - (a.x + a.width), a.x - (b.x + b.width));
  const int down = std::max(b.y - (a.y + a.height), a.y - (b.y + b.height));
  return std::max({across, down, 0});
}

}  // namespace

TEST_CASE(
    "labels: no two pieces of text overlap, no label enters the caption band or lies on an "
    "object") {
  const int width = 640, height = 360;
  const int band = int(std::lround(110.0 * height / 720));  // common/draw/layout.cpp
  const int apart = int(std::lround(12.0 * height / 720));  // common/draw/captions.cpp
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"00_pipeline", {"--lang", "hu"}},
      {"00_pipeline", {"--point", "-1,-1,1", "--frames", "5"}},
      {"01_translation", {}},
      {"01_translation", {"--t", "0.3,0,0"}},
      {"01_translation", {"--t", "-3,2,3", "--lang", "hu"}},
      {"02_rotation", {"--axis", "x", "--phi", "-120", "--lang", "hu"}},
      {"02_rotation", {"--pivot", "1.8,1,0", "--axis", "z", "--lang", "hu"}},
      {"02_rotation", {"--pivot", "0,1.5,0", "--axis", "y", "--lang", "hu"}},
      {"03_scaling", {"--s", "1.8,1,1", "--frame", "1,1,0", "--lang", "hu"}},
      {"03_scaling", {"--s", "5,5,5", "--frames", "3"}},
      {"04_shear", {}},
      {"04_shear", {"--shear", "yx", "--lang", "hu"}},
      {"04_shear", {"--shear", "zy", "--s", "3"}},
      {"04_shear", {"--t", "0.5", "--lang", "hu"}},
      {"05_composition", {}},
      {"05_composition", {"--lang", "hu", "--frames", "4"}},
      {"05_composition", {"--order", "SRT,RST", "--t", "0,0,0.5", "--phi", "-40"}},
      {"05_composition", {"--order", "TRS,TSR", "--s", "1.5,1.5,1.5", "--lang", "hu"}},
      {"06_rigid_normals", {"--lang", "hu", "--s", "-2,0.5,1", "--frames", "3"}},
      {"06_rigid_normals", {"--lang", "hu", "--s", "1.5,1.5,1.5"}},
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
      {"13_rotate_to", {"--s", "1,0,0", "--t", "2,0,0", "--lang", "hu"}},
      {"13_rotate_to", {"--s", "1,0,0", "--t", "-1,3e-7,0", "--lang", "hu"}},
      {"11_quaternion", {"--p", "0.5,2,0.7", "--lang", "hu"}},
      {"14_skinning", {"--lang", "hu"}},
      {"14_skinning", {"--bend", "150", "--twist", "180", "--frames", "3"}},
  };
  for (const auto& [lesson, args] : cases) {
    std::string shown = lesson;
    for (const std::string& a : args) shown += " " + a;
    INFO(shown);
    const hg::json::Value doc =
        captioned(lesson, std::to_string(width) + "x" + std::to_string(height), args);
    for (const hg::json::Value& frame : doc.at("frames")) {
      const std::vector<hg::TextBox> text = boxes(frame);
      CHECK(text.size() >= 2);  // at least the title and the formula
      for (const hg::json::Value& box : frame.at("text"))
        if (box.at("kind") == "label")
          CHECK_MESSAGE(box.at("on_objects").get<int>() == 0,
                        "frame " << frame.at("index").get<int>() << ": \""
                                 << box.at("text").get<std::string>() << "\" lies on "
                                 << box.at("on_objects").get<int>() << " pixels of objects");
      for (size_t i = 0; i < text.size(); ++i) {
        if (text[i].kind == "label")
          CHECK_MESSAGE(text[i].y >= band, "frame " << frame.at("index").get<int>() << ": \""
                                                    << text[i].text << "\" in the band");
        for (size_t j = i + 1; j < text.size(); ++j) {
          CHECK_MESSAGE(!text[i].overlaps(text[j]),
                        "frame " << frame.at("index").get<int>() << ": \"" << text[i].text
                                 << "\" overlaps \"" << text[j].text << "\"");
          if (text[i].kind == "label" && text[j].kind == "label")
            CHECK_MESSAGE(gap(text[i], text[j]) >= apart,
                          "frame " << frame.at("index").get<int>() << ": \"" << text[i].text
                                   << "\" and \"" << text[j].text << "\" "
                                   << gap(text[i], text[j]) << " px apart");
        }
      }
    }
  }
}

TEST_CASE("labels: the panel lists each matrix entry as printed, in its row and column") {
  // 01_translation's panel: "T(t) =" and its matrix, as lessons/01_translation/main.cpp
  // fills it; entry k is m_ij with i = k / 4, j = k % 4.
  const hg::json::Value frame = captioned("01_translation", "1280x720").at("frames").at(0);
  const std::vector<std::string> entries = entries_after(frame, "T(t) =");
  const glm::dmat4 T = value(frame, "T");
  for (int k = 0; k < 16; ++k) CHECK(entries[k] == hg::format_entry(T[k % 4][k / 4]));
  CHECK(text_faults(frame, 1280, 720).empty());
}

TEST_CASE("labels: tiny and huge panel entries are printed as themselves, side by side") {
  // --s 1e-9 (uniform): S = diag(1e-9, 1e-9, 1e-9, 1), diag(1, 1, 1, 1/s) has 1e9.
  const hg::json::Value frame =
      captioned("03_scaling", "1280x720", {"--s", "1e-9,1e-9,1e-9"}).at("frames").at(0);
  const std::vector<std::string> S = entries_after(frame, "S(s) =");
  for (int i = 0; i < 3; ++i) CHECK(S[5 * i] == "1.0e-09");
  CHECK(S[15] == "1.00");
  CHECK(S[1] == "0.00");
  CHECK(entries_after(frame, "diag(1, 1, 1, 1/s) =")[15] == "1.0e+09");
  bool det_shown = false;  // |S| = 1e-27, not "0.00" beside "det > 0"
  for (const hg::TextBox& box : boxes(frame))
    det_shown = det_shown || box.text == "|S| = s_x s_y s_z = 1.0e-27";
  CHECK(det_shown);
  const std::vector<std::string> faults = text_faults(frame, 1280, 720);
  CHECK_MESSAGE(faults.empty(), faults.front());
}

TEST_CASE(
    "sizes: every lesson, tall, small and 4K, keeps its text in the image, unoverlapped") {
  // A tall image puts the panel below the picture; 640x360 is the smallest size captions
  // take (common/draw/layout.hpp); 3840x2160 is 4K. --samples 0: the text is what is checked.
  struct Render {
    std::string lesson;
    int width, height;
    std::unique_ptr<TempDir> dir;
    std::unique_ptr<Started> started;
  };
  std::vector<Render> renders;
  const std::pair<int, int> sizes[] = {{720, 1280}, {640, 360}, {3840, 2160}};
  for (const std::string& lesson : lesson_names())
    for (const auto& [width, height] : sizes)
      renders.push_back({lesson, width, height, std::make_unique<TempDir>(), nullptr});
  // Two at a time: each lesson spends most of a second loading, most of the rest on one core.
  const auto start = [](Render& r) {
    r.started = std::make_unique<Started>(std::vector<std::string>{
        hg::test::lesson(r.lesson), "--size",
        std::to_string(r.width) + "x" + std::to_string(r.height), "--samples", "0", "--out",
        "none", "--json", (r.dir->path / "x.json").string()});
  };
  for (size_t i = 0; i < renders.size(); ++i) {
    if (i == 0) start(renders[0]);
    if (i + 1 < renders.size()) start(renders[i + 1]);
    Render& r = renders[i];
    const Run done = r.started->wait();
    INFO(r.lesson << " --size " << r.width << "x" << r.height);
    CHECK_MESSAGE(done.exit_code == 0, done.err);
    if (done.exit_code != 0) continue;  // the next renders still say what they get wrong
    const hg::json::Value doc = hg::json::parse(slurp(r.dir->path / "x.json"));
    const hg::json::Value& frame = doc.at("frames").at(0);
    bool has_panel = false;
    for (const hg::TextBox& box : boxes(frame)) has_panel = has_panel || box.kind == "panel";
    CHECK(has_panel);
    for (const std::string& fault : text_faults(frame, r.width, r.height))
      CHECK_MESSAGE(false, fault);
    r.dir.reset();
  }
}
