// Checks shared by the lesson tests: run a lesson, read its JSON, reject bad input.
#pragma once

#include "close.hpp"
#include "io/json.hpp"
#include "run.hpp"
#include "skip.hpp"
#include "video.hpp"

#include <doctest/doctest.h>

#include <gif_lib.h>

#include <map>
#include <string>

namespace hg::test {

// The built lesson executable (HOMOGEN_LESSON_DIR comes from tests/CMakeLists.txt).
inline std::string lesson(const std::string& name) {
  return std::string(HOMOGEN_LESSON_DIR) + "/" + name;
}

// Every lesson of the list, in the slides' order: HOMOGEN_LESSON_NAMES,
// "00_pipeline,01_translation,...", comes from the lesson list in CMake.
inline std::vector<std::string> lesson_names() {
  std::vector<std::string> names;
  const std::string list = HOMOGEN_LESSON_NAMES;
  for (size_t start = 0; start < list.size();) {
    const size_t end = std::min(list.find(',', start), list.size());
    names.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return names;
}

// Runs a lesson small and plain with `args`, writing its JSON into `dir` and no picture
// (--out none: the encoders are not even loaded; an --out in `args` writes one); returns
// the JSON.
inline json::Value lesson_json(const std::string& name, const TempDir& dir,
                               std::vector<std::string> args) {
  std::vector<std::string> command = {
      lesson(name), "--plain", "--size", "160x90",
      "--out",      "none",    "--json", (dir.path / "x.json").string()};
  command.insert(command.end(), args.begin(), args.end());
  const Run r = run(command);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return json::parse(slurp(dir.path / "x.json"));
}

// Runs `name` with `args`, its picture dir/x.png and its JSON dir/x.json; returns the JSON
// (the picture is for read_png).
inline json::Value picture_and_json(const std::string& name, const TempDir& dir,
                                    const std::vector<std::string>& args) {
  std::vector<std::string> command = {lesson(name), "--out", (dir.path / "x.png").string(),
                                      "--json", (dir.path / "x.json").string()};
  command.insert(command.end(), args.begin(), args.end());
  const Run r = run(command);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return json::parse(slurp(dir.path / "x.json"));
}

// The same, captioned at 1280x720.
inline json::Value captioned_still(const std::string& name, const TempDir& dir,
                                   std::vector<std::string> args) {
  args.insert(args.begin(), {"--size", "1280x720"});
  return picture_and_json(name, dir, args);
}

// Frame 0 of lesson_json(name, args), run once per test program for each lesson and
// option set: for the cases that read only the numbers, several of which ask for the same
// run (each run costs most of a second, mostly loading shared libraries).
inline const json::Value& still(const std::string& name, const std::vector<std::string>& args) {
  static std::map<std::vector<std::string>, json::Value> runs;
  std::vector<std::string> key = args;
  key.insert(key.begin(), name);
  auto found = runs.find(key);
  if (found == runs.end()) {
    TempDir dir;
    found = runs.emplace(key, lesson_json(name, dir, args).at("frames").at(0)).first;
  }
  return found->second;
}

// Runs lesson `name` small (64x36, --plain: captions need 640x360) in `dir` with `args`,
// and checks that it exits with
// `code`, says exactly one line on stderr starting with the program name (none when
// `code` is 0), and leaves every file below `dir` as it was. Returns the run, for checks
// on what the line says.
inline Run check_rejected_in(const TempDir& dir, const std::string& name,
                             std::vector<std::string> args, int code) {
  const auto before = snapshot(dir.path);
  std::vector<std::string> command = {lesson(name), "--size", "64x36", "--plain"};
  command.insert(command.end(), args.begin(), args.end());
  const Run r = run(command, dir.path.string());
  std::string shown;
  for (const std::string& a : args) shown += " " + a;
  INFO(name << shown << " -> " << r.err);
  CHECK(r.exit_code == code);
  REQUIRE(r.err_lines().size() == (code == 0 ? 0u : 1u));
  if (code != 0) CHECK(r.err_lines()[0].rfind(name + ": ", 0) == 0);
  CHECK(snapshot(dir.path) == before);
  return r;
}

// A bad invocation, in a fresh folder that holds an old image at --out: the old image
// stays as it was (see check_rejected_in).
inline Run check_rejected(const std::string& name, std::vector<std::string> args, int code) {
  TempDir dir;
  std::ofstream(dir.path / "old.png") << "an image from an earlier run";
  args.insert(args.begin(), {"--out", "old.png"});
  return check_rejected_in(dir, name, args, code);
}

// The number of frames in a GIF (giflib) or an MP4 (decoded through FFmpeg: OpenImageIO's
// FFmpeg reader loses frames of short videos, and leaks).
inline int frames_in(const std::filesystem::path& animation) {
  if (animation.extension() == ".mp4") {
    const std::string bytes = slurp(animation);
    return int(test_video::decode({bytes.begin(), bytes.end()}).frames.size());
  }
  int error = 0;
  GifFileType* gif = DGifOpenFileName(animation.c_str(), &error);
  if (!gif) return 0;
  const int count = DGifSlurp(gif) == GIF_OK ? gif->ImageCount : 0;
  DGifCloseFile(gif, &error);
  return count;
}

// Readers of a lesson's JSON frame: its "objects" and its "values".

// Whether a frame has an object called `name`.
inline bool has_object(const json::Value& frame, const std::string& name) {
  for (const json::Value& o : frame.at("objects"))
    if (o.at("name").get<std::string>() == name) return true;
  return false;
}

// The object called `name` in a frame; FAILs, naming it, when the frame has none.
inline const json::Value& object(const json::Value& frame, const std::string& name) {
  for (const json::Value& o : frame.at("objects"))
    if (o.at("name").get<std::string>() == name) return o;
  FAIL("no object " << name);
  throw;  // not reached: FAIL throws
}

// The model matrix of the object called `name` in a frame (FAILs when there is none).
inline glm::dmat4 model_of(const json::Value& frame, const std::string& name) {
  return json::to_mat4(object(frame, name).at("model"));
}

// The 4x4 matrix `key` of a frame's "values".
inline glm::dmat4 value(const json::Value& frame, const std::string& key) {
  return json::to_mat4(frame.at("values").at(key));
}

// A vector from JSON [x, y, z].
inline glm::dvec3 vec3(const json::Value& v) {
  return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

// A quaternion from JSON [x, y, z, w], w the scalar part.
inline slide::Quat quat(const json::Value& v) {
  return slide::Quat{vec3(v), v.at(3).get<double>()};
}

// Where world point `p` lies on an image `height` pixels tall, through the camera of the
// object called `name` (its view, projection and GL viewport): pixels from the top-left
// corner, as the JSON's text boxes are.
inline glm::dvec2 pixel_of(const json::Value& frame, const std::string& name, glm::dvec3 p,
                           int height) {
  const json::Value& o = object(frame, name);
  const glm::dvec4 clip =
      json::to_mat4(o.at("projection")) * json::to_mat4(o.at("view")) * glm::dvec4(p, 1.0);
  const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
  const json::Value& v = o.at("viewport");  // [x, y, w, h], origin bottom-left
  const double x = v.at(0).get<double>() + (ndc.x + 1) * v.at(2).get<double>() / 2;
  const double y = v.at(1).get<double>() + (ndc.y + 1) * v.at(3).get<double>() / 2;
  return {x, height - y};
}

}  // namespace hg::test
