// The contract every lesson keeps (docs/LESSON_CONTRACT.md): common options, exit codes,
// one-line errors and untouched files. Run for each lesson of the list.
#include "../support/lesson.hpp"
#include "../support/png.hpp"
#include "io/picture_digest.hpp"

#include "gl/context.hpp"

#include <cstdlib>
#include <cstring>

using namespace hg::test;

namespace {

// HOMOGEN_LESSON_NAMES: "01_translation,04_shear,..." from the lesson list in CMake; the
// environment variable HOMOGEN_LESSON, where set, narrows it to that one lesson.
std::vector<std::string> lessons() {
  if (const char* one = std::getenv("HOMOGEN_LESSON")) return {one};
  return lesson_names();
}

// The lesson that stands for all in the checks of common/ alone.
std::string first_lesson() {
  const std::string list = HOMOGEN_LESSON_NAMES;
  return list.substr(0, list.find(','));
}

}  // namespace

// Two kinds of case. "contract: ..." runs for every lesson: what a lesson could break on
// its own (its --help, its options reaching the common parser, its frames, its JSON, its
// pixels). "common contract: ..." runs once, through the first lesson: what the shared
// code decides for every lesson alike (exit codes for paths, devices and samples; the
// backends under softpipe). Each process run costs most of a second, mostly loading
// shared libraries, so the per-lesson list is kept short.

TEST_CASE("contract: --help lists every common option and exits 0") {
  for (const std::string& name : lessons()) {
    const Run r = run({lesson(name), "--help"});
    CHECK(r.exit_code == 0);
    for (const char* option :
         {"--out", "--size", "--samples", "--backend", "--device", "--frames", "--fps",
          "--anim", "--json", "--plain", "--lang", "--about"})
      CHECK_MESSAGE(r.out.find(option) != std::string::npos,
                    name << " --help lacks " << option);
  }
}

TEST_CASE("contract: an unknown option exits 2 with one line and touches no file") {
  for (const std::string& name : lessons()) check_rejected(name, {"--bogus"}, 2);
}

TEST_CASE(
    "contract: an animation writes its GIF, one PNG and one JSON frame per frame, "
    "the same bytes every time") {
  for (const std::string& name : lessons()) {
    TempDir dir;
    for (const char* stem : {"a", "b"}) {
      const Run r = run({lesson(name), "--size", "640x360", "--frames", "3", "--out",
                         (dir.path / (std::string(stem) + ".png")).string(), "--json",
                         (dir.path / (std::string(stem) + ".json")).string()});
      REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    }
    CHECK(frames_in(dir.path / "a.gif") == 3);
    for (const char* frame : {"frame_0000.png", "frame_0002.png"})
      CHECK(std::filesystem::exists(dir.path / "a" / frame));
    CHECK_FALSE(std::filesystem::exists(dir.path / "a" / "frame_0003.png"));
    CHECK_FALSE(std::filesystem::exists(dir.path / "a.png"));
    // The same command gives the same pixels.
    for (const char* frame : {"frame_0000.png", "frame_0001.png", "frame_0002.png"})
      CHECK_MESSAGE(slurp(dir.path / "a" / frame) == slurp(dir.path / "b" / frame),
                    name << " " << frame << " differs between two runs");
    CHECK(slurp(dir.path / "a.gif") == slurp(dir.path / "b.gif"));

    const hg::json::Value doc = hg::json::parse(slurp(dir.path / "a.json"));
    CHECK(doc.at("lesson").get<std::string>() == name);
    const std::string backend = doc.at("renderer").at("backend").get<std::string>();
    CHECK((backend == "egl-device" || backend == "egl-surfaceless" || backend == "osmesa"));
    CHECK(doc.at("size").at(0).get<double>() == 640);
    REQUIRE(doc.at("frames").size() == 3);
    for (size_t k = 0; k < 3; ++k) {
      CHECK(doc.at("frames").at(k).at("index").get<double>() == double(k));
      CHECK(doc.at("frames").at(k).at("progress").get<double>() ==
            doctest::Approx(double(k) / 2));  // k/(N-1)
      CHECK_FALSE(doc.at("frames").at(k).at("objects").empty());
    }
  }
}

TEST_CASE("contract: Mesa's softpipe rasterizer (GL 3.3 core, no MSAA) renders every lesson") {
  // Under auto this machine's EGL device must take softpipe itself: a fallback to OSMesa
  // would leave EGL untested there (a debug build once asked for a debug context softpipe
  // refuses). The other backends by name: "common contract: ... softpipe" below.
  setenv("GALLIUM_DRIVER", "softpipe", 1);  // inherited by the lessons run below
  for (const std::string& name : lessons()) {
    TempDir dir;
    INFO(name);
    const hg::json::Value doc =
        lesson_json(name, dir, {"--out", (dir.path / "x.png").string()});
    CHECK(doc.at("renderer").at("backend").get<std::string>() == "egl-device");
    CHECK(doc.at("renderer").at("gl_renderer").get<std::string>() == "softpipe");
    CHECK(doc.at("renderer").at("gl_version").get<std::string>().rfind("3.3", 0) == 0);
    CHECK(std::filesystem::file_size(dir.path / "x.png") > 0);
  }
  unsetenv("GALLIUM_DRIVER");
}

// What follows is decided by common/ alone; the first lesson of the list stands for all.

TEST_CASE("common contract: bad common options exit 2 with one line and touch no file") {
  // A few as programs (the whole list is checked in-process in tests/unit/test_cli.cpp):
  // the exit code, the one line on stderr, the untouched folder.
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--size", "10x10"}, {"--lang", "en\nhu"}, {"--json", "--plain"}})
    check_rejected(first_lesson(), args, 2);
}

TEST_CASE(
    "common contract: a size too small for captions exits 2 with one line; --plain takes it") {
  // Captions need 640x360, or 420x640 taller than wide (common/draw/layout.hpp): 64x64 and
  // 16x4096 have no legible layout. Checked before any GL work, so no file is touched.
  for (const char* size : {"64x64", "16x4096", "639x360", "419x640"}) {
    TempDir dir;
    const Run r =
        run({lesson(first_lesson()), "--size", size, "--out", "x.png"}, dir.path.string());
    INFO("--size " << size << ": " << r.err);
    CHECK(r.exit_code == 2);
    REQUIRE(r.err_lines().size() == 1);
    CHECK(r.err_lines()[0].rfind(first_lesson() + ": --size " + size + ": captions need", 0) ==
          0);
    CHECK(r.err_lines()[0].find("--plain") != std::string::npos);
    CHECK(std::filesystem::is_empty(dir.path));
    const Run plain = run({lesson(first_lesson()), "--size", size, "--plain", "--out", "x.png"},
                          dir.path.string());
    CHECK_MESSAGE(plain.exit_code == 0, plain.err);
    CHECK(std::filesystem::exists(dir.path / "x.png"));
  }
}

TEST_CASE("common contract: --about prints the lesson's one line, exits 0, writes nothing") {
  TempDir dir;
  const Run r = run({lesson(first_lesson()), "--about"}, dir.path.string());
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.rfind(first_lesson() + "  ", 0) == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == 1);
  CHECK(std::filesystem::is_empty(dir.path));
}

TEST_CASE(
    "common contract: --anim chooses the animation's files; the frames are always there") {
  TempDir dir;
  const auto animate = [&](const std::string& stem, const char* anim) {
    const Run r = run({lesson(first_lesson()), "--size", "640x360", "--frames", "3", "--anim",
                       anim, "--out", (dir.path / (stem + ".png")).string()});
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  };
  animate("both", "mp4,gif");
  CHECK(frames_in(dir.path / "both.mp4") == 3);
  CHECK(frames_in(dir.path / "both.gif") == 3);
  animate("none", "none");
  CHECK(std::filesystem::exists(dir.path / "none" / "frame_0002.png"));
  const auto files = std::filesystem::directory_iterator(dir.path);
  CHECK(std::distance(begin(files), end(files)) == 4);  // both.mp4, both.gif, both/, none/
  for (const char* anim : {"webp", "gif,gif", "none,gif", ""})
    check_rejected(first_lesson(), {"--frames", "3", "--anim", anim}, 2);
}

TEST_CASE(
    "common contract: --about=json is the same lesson as one JSON object, writes nothing") {
  TempDir dir;
  const Run r = run({lesson(first_lesson()), "--about=json"}, dir.path.string());
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(std::filesystem::is_empty(dir.path));
  const hg::json::Value about = hg::json::parse(r.out);
  const auto text = [&about](const char* key, const char* lang) {
    return about.at(key).at(lang).get<std::string>();
  };
  CHECK(about.at("id").get<std::string>() == first_lesson());
  // The text form says the same: "NN_name  Hungarian title (English title): summary".
  CHECK(run({lesson(first_lesson()), "--about"}).out ==
        first_lesson() + "  " + text("title", "hu") + " (" + text("title", "en") +
            "): " + text("summary", "en") + "\n");
  CHECK_FALSE(text("formula", "en").empty());
  CHECK_FALSE(text("formula", "hu").empty());
  // The summary in both languages, as the title (the Hungarian gallery shows it).
  CHECK_FALSE(text("summary", "hu").empty());
  CHECK(text("summary", "hu") != text("summary", "en"));
}

TEST_CASE("common contract: --about to a full stdout, or --about=xml, exits with one line") {
  const Run full = run({"/bin/sh", "-c", lesson(first_lesson()) + " --about=json >/dev/full"});
  CHECK(full.exit_code == 3);
  CHECK(full.err_lines() ==
        std::vector<std::string>{first_lesson() + ": cannot write --about to stdout"});
  check_rejected(first_lesson(), {"--about=xml"}, 2);
}

TEST_CASE("common contract: --help answers beside anything; --about and --diagnose alone") {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--help", "--bogus"}, {"--size", "1x1", "--help"}, {"--about=xml", "--help"}}) {
    std::vector<std::string> command = {lesson(first_lesson())};
    command.insert(command.end(), args.begin(), args.end());
    const Run r = run(command);
    INFO(args[0] << " " << args[1]);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("--about") != std::string::npos);
  }
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"--about", "--diagnose"},
                                             {"--diagnose", "--about=json"},
                                             {"--diagnose", "--diagnose=json"},
                                             {"--about", "--about=json"},
                                             {"--about", "--plain"}})
    check_rejected(first_lesson(), args, 2);
  // A stdout that cannot take the help is exit 3, as for --about and --diagnose.
  const Run full = run({"/bin/sh", "-c", lesson(first_lesson()) + " --help >/dev/full"});
  CHECK(full.exit_code == 3);
  CHECK(full.err_lines() ==
        std::vector<std::string>{first_lesson() + ": cannot write --help to stdout"});
}

TEST_CASE("common contract: an option only an animation reads needs --frames") {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--anim", "mp4"}, {"--fps", "7"}, {"--frames", "1", "--anim", "gif"}}) {
    const Run r = check_rejected(first_lesson(), args, 2);
    CHECK(r.err.find(args[args.size() - 2] + " is for an animation: give --frames") !=
          std::string::npos);
  }
}

TEST_CASE("common contract: the errors say what is wrong with an output's name") {
  TempDir dir;
  std::filesystem::create_directory(dir.path / "o");
  CHECK(check_rejected_in(dir, first_lesson(), {"--out", "o/.png"}, 2)
            .err.find("\"o/.png\" has no name before .png") != std::string::npos);
  CHECK(check_rejected_in(
            dir, first_lesson(),
            {"--frames", "3", "--anim", "gif", "--out", "o/v.png", "--json", "o/v.gif"}, 3)
            .err.find("--json o/v.gif is the same file as o/v.gif (the GIF that --out o/v.png "
                      "implies)") != std::string::npos);
}

TEST_CASE("common contract: a user's file in a frames folder is kept: exit 3, one line") {
  TempDir dir;
  const std::filesystem::path anim = dir.path / "anim";
  std::filesystem::create_directory(anim);
  const std::vector<std::string> animate = {"--frames", "2",     "--anim",
                                            "none",     "--out", "anim.png"};
  std::ofstream(anim / "frame_00000.png") << "notes";  // five digits: not homogen's name
  CHECK(check_rejected_in(dir, first_lesson(), animate, 3).err.find("frame_00000.png") !=
        std::string::npos);
  std::filesystem::rename(anim / "frame_00000.png", anim / "frame_0000.png");
  check_rejected_in(dir, first_lesson(), animate, 3);  // homogen's name, the user's notes
  // A PNG cut short: libpng's own complaint must not make the error two lines.
  const Run made =
      run({lesson(first_lesson()), "--plain", "--size", "64x36", "--out", "frame.png"},
          dir.path.string());
  REQUIRE(made.exit_code == 0);
  const std::string png = slurp(dir.path / "frame.png");
  std::ofstream(anim / "frame_0000.png", std::ios::binary) << png.substr(0, png.size() / 2);
  CHECK(check_rejected_in(dir, first_lesson(), animate, 3).err.find("not a whole PNG") !=
        std::string::npos);
}

TEST_CASE("common contract: a re-run replaces its animation's files and keeps the --json") {
  TempDir dir;
  std::filesystem::create_directory(dir.path / "r");
  const auto animate = [&](const char* frames, const char* anim, bool json) {
    std::vector<std::string> command = {lesson(first_lesson()),
                                        "--plain",
                                        "--size",
                                        "64x36",
                                        "--frames",
                                        frames,
                                        "--anim",
                                        anim,
                                        "--out",
                                        "r/x.png"};
    if (json) command.insert(command.end(), {"--json", "r/x.json"});
    return run(command, dir.path.string());
  };
  REQUIRE(animate("4", "gif,mp4", true).exit_code == 0);
  const std::string json = slurp(dir.path / "r" / "x.json");
  const Run again = animate("2", "gif", false);
  REQUIRE(again.exit_code == 0);
  CHECK(again.err.empty());
  CHECK(frames_in(dir.path / "r" / "x.gif") == 2);
  CHECK_FALSE(std::filesystem::exists(dir.path / "r" / "x.mp4"));  // the first run's, removed
  CHECK(slurp(dir.path / "r" / "x.json") == json);                 // the user's, kept
  // An MP4 that no stamp vouches for is kept, and named.
  std::ofstream(dir.path / "r" / "x.mp4") << "a video of the user's";
  const Run third = animate("2", "gif", false);
  CHECK(third.exit_code == 0);
  CHECK(third.err_lines() ==
        std::vector<std::string>{first_lesson() +
                                 ": kept r/x.mp4: this run did not write it, and no stamp "
                                 "shows it unchanged since homogen wrote it (yours, or from "
                                 "an earlier run)"});
  CHECK(slurp(dir.path / "r" / "x.mp4") == "a video of the user's");
}

TEST_CASE("common contract: --samples above GL_MAX_SAMPLES exits 2, never clamped") {
  check_rejected(first_lesson(), {"--samples", "64"}, 2);
}

TEST_CASE("common contract: an output in a missing directory exits 3 and writes nothing") {
  check_rejected(first_lesson(), {"--out", "/nonexistent-homogen/x.png"}, 3);
  check_rejected(first_lesson(), {"--json", "/nonexistent-homogen/x.json"}, 3);
  check_rejected(first_lesson(), {"--frames", "3", "--out", "/nonexistent-homogen/x.png"}, 3);
}

TEST_CASE("common contract: a missing EGL device exits 5 and writes nothing") {
  check_rejected(first_lesson(), {"--backend", "egl-device", "--device", "15"}, 5);
}

TEST_CASE("common contract: softpipe on each backend by name") {
  std::vector<std::string> backends = {"egl-device", "egl-surfaceless"};
  if (hg::osmesa_available()) backends.push_back("osmesa");
  setenv("GALLIUM_DRIVER", "softpipe", 1);
  for (const std::string& backend : backends) {
    TempDir dir;
    INFO("--backend " << backend);
    const hg::json::Value doc = lesson_json(first_lesson(), dir, {"--backend", backend});
    CHECK(doc.at("renderer").at("backend").get<std::string>() == backend);
    CHECK(doc.at("renderer").at("gl_renderer").get<std::string>() == "softpipe");
  }
  unsetenv("GALLIUM_DRIVER");
}

namespace {

// The shared libraries a run of the first lesson loaded, as the dynamic loader reports them
// (LD_DEBUG=files, on stderr): each "file=NAME [0];  needed by" or "dynamically loaded by".
std::string libraries_loaded(const std::vector<std::string>& args, const TempDir& dir) {
  std::vector<std::string> argv = {lesson(first_lesson())};
  argv.insert(argv.end(), args.begin(), args.end());
  setenv("LD_DEBUG", "files", 1);
  const Run r = run(argv, dir.path.string());
  unsetenv("LD_DEBUG");
  return r.err;
}

}  // namespace

TEST_CASE(
    "common contract: words and a still load no image library; an animation loads the "
    "encoder module") {
  TempDir dir;
  for (const std::vector<std::string>& words :
       std::vector<std::vector<std::string>>{{"--help"},
                                             {"--about"},
                                             {"--about=json"},
                                             {"--bogus"},
                                             {"--size", "12x"},
                                             {"--diagnose"}}) {
    INFO(words[0]);
    const std::string loaded = libraries_loaded(words, dir);
    CHECK(loaded.find("file=") != std::string::npos);  // the loader did report
    for (const char* heavy : {"libOpenImageIO", "libavcodec", "homogen-encoders"})
      CHECK_MESSAGE(loaded.find(heavy) == std::string::npos, heavy << " was loaded");
    // --diagnose probes GL, so loads Mesa's driver and its LLVM; so does every run under
    // the asan preset, which preloads the driver (tests/sanitizers/lsan.supp says why).
    const char* preload = std::getenv("LD_PRELOAD");
    const bool driver_preloaded = preload && std::strstr(preload, "swrast_dri");
    if (words[0] != "--diagnose" && !driver_preloaded)
      CHECK(loaded.find("libLLVM") == std::string::npos);
  }
  // A still's PNG is homogen-png's to encode (io/png_process.hpp); the frames of an
  // animation are the module's, in the lesson's own process.
  const std::string still = libraries_loaded({"--plain", "--size", "64x64"}, dir);
  CHECK(still.find("file=") != std::string::npos);
  for (const char* heavy : {"libOpenImageIO", "libavcodec", "homogen-encoders"})
    CHECK_MESSAGE(still.find(heavy) == std::string::npos, heavy << " was loaded by a still");
  CHECK(std::filesystem::exists(dir.path / "out" / (first_lesson() + ".png")));
  const std::string animation = libraries_loaded(
      {"--plain", "--size", "64x64", "--frames", "2", "--anim", "gif", "--out", "a.png"}, dir);
  CHECK(animation.find("homogen-encoders.so") != std::string::npos);
  CHECK(animation.find("libOpenImageIO") != std::string::npos);
  CHECK(std::filesystem::exists(dir.path / "a.gif"));
}

TEST_CASE("common contract: a lesson without its encoder module exits 4, one line, no file") {
  // An installed lesson moved away from ../lib/homogen/: words still work, a render cannot.
  TempDir dir;
  std::filesystem::create_directory(dir.path / "bin");
  const std::filesystem::path copy = dir.path / "bin" / first_lesson();
  std::filesystem::copy_file(lesson(first_lesson()), copy);
  CHECK(run({copy.string(), "--help"}).exit_code == 0);
  const Run r = run({copy.string(), "--out", (dir.path / "x.png").string(), "--frames", "2",
                     "--anim", "gif,mp4"});
  CHECK(r.exit_code == 4);
  CHECK(r.err.find('\n') == r.err.size() - 1);
  CHECK(r.err.find("the encoder module: " + (dir.path / "lib" / "homogen").string() +
                   "/homogen-encoders.so: cannot open shared object file") !=
        std::string::npos);
  std::vector<std::string> left;
  for (const auto& item : std::filesystem::directory_iterator(dir.path))
    left.push_back(item.path().filename().string());
  CHECK(left == std::vector<std::string>{"bin"});  // no x.png, x/, x.gif, x.mp4, temporary
}

TEST_CASE("common contract: a still whose PNG encoder is missing or fails exits 4, one line") {
  TempDir dir;
  std::filesystem::create_directory(dir.path / "bin");
  const std::filesystem::path copy = dir.path / "bin" / first_lesson();
  std::filesystem::copy_file(lesson(first_lesson()), copy);
  const std::filesystem::path encoder = dir.path / "lib" / "homogen" / "homogen-png";
  const std::vector<std::string> still = {copy.string(), "--out", (dir.path / "x.png").string(),
                                          "--size",      "64x36", "--plain"};
  SUBCASE("missing") {
    const auto before = snapshot(dir.path);  // a failed run leaves it as it was
    const Run r = run(still);
    CHECK(r.exit_code == 4);
    CHECK(r.err == first_lesson() + ": the PNG encoder " + encoder.string() +
                       ": No such file or directory\n");
    CHECK(snapshot(dir.path) == before);
  }
  SUBCASE("ends without an answer") {  // e.g. a library of its own missing
    std::filesystem::create_directories(encoder.parent_path());
    std::ofstream(encoder)
        << "#!/bin/sh\necho 'cannot start: no libOpenImageIO' >&2\nexit 127\n";
    std::filesystem::permissions(encoder, std::filesystem::perms::owner_all);
    const auto before = snapshot(dir.path);
    const Run r = run(still);
    CHECK(r.exit_code == 4);
    CHECK(r.err == first_lesson() + ": the PNG encoder " + encoder.string() +
                       " exited with 127: cannot start: no libOpenImageIO\n");
    CHECK(snapshot(dir.path) == before);
  }
}

TEST_CASE("common contract: --out none writes only the --json, the same numbers and text") {
  TempDir dir;
  const std::string json = (dir.path / "n.json").string();
  const Run none = run({lesson(first_lesson()), "--out", "none", "--json", json});
  REQUIRE_MESSAGE(none.exit_code == 0, none.err);
  std::vector<std::string> written;
  for (const auto& item : std::filesystem::directory_iterator(dir.path))
    written.push_back(item.path().filename().string());
  CHECK(written == std::vector<std::string>{"n.json"});
  const hg::json::Value numbers = lesson_json(first_lesson(), dir, {"--size", "1280x720"});
  const Run with_picture = run({lesson(first_lesson()), "--out", (dir.path / "p.png").string(),
                                "--json", (dir.path / "p.json").string()});
  REQUIRE(with_picture.exit_code == 0);
  CHECK(hg::json::parse(slurp(dir.path / "p.json")).at("frames") ==
        hg::json::parse(slurp(json)).at("frames"));  // values, objects, text boxes, picture
  CHECK(numbers.at("frames").size() == 1);
  // The picture's digest is that of the PNG's pixels as a decoder reads them.
  const hg::Image written_png = hg::test::read_png(dir.path / "p.png");
  const hg::json::Value picture = hg::json::parse(slurp(json)).at("frames").at(0).at("picture");
  CHECK(picture.at("crc32").get<std::string>() == hg::picture_digest(written_png));
  CHECK(picture.at("width").get<int>() == written_png.width);
  CHECK(picture.at("height").get<int>() == written_png.height);
  // Nothing to write at all, or an animation's files without a picture: exit 2.
  check_rejected(first_lesson(), {"--out", "none"}, 2);
  check_rejected(first_lesson(),
                 {"--out", "none", "--json", "n.json", "--frames", "3", "--anim", "gif"}, 2);
}
