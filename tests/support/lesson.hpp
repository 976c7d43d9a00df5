// Checks shared by the lesson tests: run a lesson, read its JSON, reject bad input.
#pragma once

#include "close.hpp"
#include "json.hpp"
#include "run.hpp"

#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

namespace hg::test {

// The built lesson executable (HOMOGEN_LESSON_DIR comes from tests/CMakeLists.txt).
inline std::string lesson(const std::string& name) {
  return std::string(HOMOGEN_LESSON_DIR) + "/" + name;
}

// Runs a lesson small and plain with `args`, writing into `dir`; returns its JSON.
inline json::Value lesson_json(const std::string& name, const TempDir& dir,
                               std::vector<std::string> args) {
  std::vector<std::string> command = {lesson(name), "--plain",
                                      "--size",     "160x90",
                                      "--out",      (dir.path / "x.png").string(),
                                      "--json",     (dir.path / "x.json").string()};
  command.insert(command.end(), args.begin(), args.end());
  const Run r = run(command);
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  return json::parse(slurp(dir.path / "x.json"));
}

// A bad invocation: exits with `code`, says one line on stderr starting with the
// program name, and creates or changes no file (an old image at --out stays as it was).
// Returns the run, for checks on what the line says.
inline Run check_rejected(const std::string& name, std::vector<std::string> args, int code) {
  TempDir dir;
  std::ofstream(dir.path / "old.png") << "an image from an earlier run";
  const auto before = snapshot(dir.path);
  std::vector<std::string> command = {lesson(name), "--size", "64x36", "--out",
                                      (dir.path / "old.png").string()};
  command.insert(command.end(), args.begin(), args.end());
  const Run r = run(command);
  std::string shown;
  for (const std::string& a : args) shown += " " + a;
  INFO(name << shown << " -> " << r.err);
  CHECK(r.exit_code == code);
  REQUIRE(r.err_lines().size() == 1);
  CHECK(r.err_lines()[0].rfind(name + ": ", 0) == 0);
  CHECK(snapshot(dir.path) == before);
  return r;
}

// The number of frames in a GIF.
inline int gif_frames(const std::filesystem::path& gif) {
  auto in = OIIO::ImageInput::open(gif.string());
  if (!in) return 0;
  int count = 0;
  while (in->seek_subimage(count, 0)) ++count;
  return count;
}

}  // namespace hg::test
