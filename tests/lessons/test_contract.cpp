// The contract every lesson keeps (docs/LESSON_CONTRACT.md): common options, exit codes,
// one-line errors and untouched files. Run for each lesson of the list.
#include "../support/lesson.hpp"

#include "context.hpp"

using namespace hg::test;

namespace {

// HOMOGEN_LESSON_NAMES: "01_translation,04_shear,..." from the lesson list in CMake; the
// environment variable HOMOGEN_LESSON, where set, narrows it to that one lesson.
std::vector<std::string> lessons() {
  if (const char* one = std::getenv("HOMOGEN_LESSON")) return {one};
  std::vector<std::string> names;
  std::string list = HOMOGEN_LESSON_NAMES;
  for (size_t start = 0; start < list.size();) {
    const size_t end = std::min(list.find(',', start), list.size());
    names.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return names;
}

}  // namespace

TEST_CASE("contract: bad common options exit 2 with one line and touch no file") {
  // A few as programs (the whole list is checked in-process in tests/unit/test_cli.cpp):
  // the exit code, the one line on stderr, the untouched folder.
  const std::vector<std::vector<std::string>> cases = {
      {"--bogus"}, {"--size", "10x10"}, {"--lang", "en\nhu"}, {"--json", "--plain"}};
  for (const std::string& name : lessons())
    for (const auto& args : cases) check_rejected(name, args, 2);
}

TEST_CASE("contract: --samples above GL_MAX_SAMPLES exits 2, never clamped") {
  for (const std::string& name : lessons()) check_rejected(name, {"--samples", "64"}, 2);
}

TEST_CASE("contract: an output in a missing directory exits 3 and writes nothing") {
  for (const std::string& name : lessons()) {
    check_rejected(name, {"--out", "/nonexistent-homogen/x.png"}, 3);
    check_rejected(name, {"--json", "/nonexistent-homogen/x.json"}, 3);
    check_rejected(name, {"--frames", "3", "--out", "/nonexistent-homogen/x.png"}, 3);
  }
}

TEST_CASE("contract: a missing EGL device exits 5 and writes nothing") {
  for (const std::string& name : lessons())
    check_rejected(name, {"--backend", "egl-device", "--device", "15"}, 5);
}

TEST_CASE("contract: --help lists every common option and exits 0") {
  for (const std::string& name : lessons()) {
    const Run r = run({lesson(name), "--help"});
    CHECK(r.exit_code == 0);
    for (const char* option : {"--out", "--size", "--samples", "--backend", "--device",
                               "--frames", "--fps", "--json", "--plain", "--lang"})
      CHECK_MESSAGE(r.out.find(option) != std::string::npos,
                    name << " --help lacks " << option);
  }
}

TEST_CASE("contract: the JSON names the lesson, the backend and one frame per image") {
  for (const std::string& name : lessons()) {
    TempDir dir;
    const hg::json::Value doc = lesson_json(name, dir, {"--frames", "3"});
    CHECK(doc.at("lesson").get<std::string>() == name);
    const std::string backend = doc.at("renderer").at("backend").get<std::string>();
    CHECK((backend == "egl-device" || backend == "egl-surfaceless" || backend == "osmesa"));
    CHECK(doc.at("size").at(0).get<double>() == 160);
    REQUIRE(doc.at("frames").size() == 3);
    for (size_t k = 0; k < 3; ++k) {
      CHECK(doc.at("frames").at(k).at("index").get<double>() == double(k));
      CHECK(doc.at("frames").at(k).at("t").get<double>() ==
            doctest::Approx(double(k) / 2));  // k/(N-1)
      CHECK_FALSE(doc.at("frames").at(k).at("objects").empty());
    }
  }
}

TEST_CASE("contract: an animation writes its GIF and one PNG per frame, not the still") {
  for (const std::string& name : lessons()) {
    TempDir dir;
    const Run r = run({lesson(name), "--size", "96x54", "--frames", "4", "--out",
                       (dir.path / "anim.png").string()});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    CHECK(gif_frames(dir.path / "anim.gif") == 4);
    for (const char* frame : {"frame_0000.png", "frame_0003.png"})
      CHECK(std::filesystem::exists(dir.path / "anim" / frame));
    CHECK_FALSE(std::filesystem::exists(dir.path / "anim" / "frame_0004.png"));
    CHECK_FALSE(std::filesystem::exists(dir.path / "anim.png"));
  }
}

TEST_CASE("contract: the same command gives the same pixels") {
  for (const std::string& name : lessons()) {
    TempDir dir;
    for (const char* out : {"a.png", "b.png"})
      REQUIRE(run({lesson(name), "--size", "160x90", "--out", (dir.path / out).string()})
                  .exit_code == 0);
    CHECK(slurp(dir.path / "a.png") == slurp(dir.path / "b.png"));
  }
}

TEST_CASE("contract: Mesa's softpipe rasterizer (GL 3.3 core, no MSAA) renders every lesson") {
  // Under auto this machine's EGL device must take softpipe itself: a fallback to OSMesa
  // would leave EGL untested there (a debug build once asked for a debug context softpipe
  // refuses). Each backend is also asked for by name.
  std::vector<std::pair<std::string, std::string>> runs = {
      {"auto", "egl-device"}, {"egl-surfaceless", "egl-surfaceless"}};
  if (hg::osmesa_available()) runs.push_back({"osmesa", "osmesa"});
  setenv("GALLIUM_DRIVER", "softpipe", 1);  // inherited by the lessons run below
  for (const std::string& name : lessons())
    for (const auto& [asked, expected] : runs) {
      TempDir dir;
      INFO(name << " --backend " << asked);
      const hg::json::Value doc = lesson_json(name, dir, {"--backend", asked});
      CHECK(doc.at("renderer").at("backend").get<std::string>() == expected);
      CHECK(doc.at("renderer").at("gl_renderer").get<std::string>() == "softpipe");
      CHECK(doc.at("renderer").at("gl_version").get<std::string>().rfind("3.3", 0) == 0);
      CHECK(std::filesystem::file_size(dir.path / "x.png") > 0);
    }
  unsetenv("GALLIUM_DRIVER");
}
