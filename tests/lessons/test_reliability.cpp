// No data lost, ever: a lesson run as a hostile user or a hostile machine would run it.
// Each case is a defect once seen (a full disk, a folder of the user's, colliding
// outputs, a signal halfway through) and checks that the user's files stay as they were.
// The output code is shared by every lesson, so one lesson stands for all.
#include "../support/lesson.hpp"

#include <chrono>
#include <csignal>
#include <thread>

using namespace hg::test;
namespace fs = std::filesystem;

namespace {

const std::string lesson_name = "01_translation";

void put(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A refused run of the lesson in `dir`: see check_rejected_in.
Run expect_refused(const TempDir& dir, std::vector<std::string> args, int code) {
  return check_rejected_in(dir, lesson_name, std::move(args), code);
}

// Waits (up to 60 s) until `present()` holds.
bool appears(const std::function<bool()>& present) {
  for (int i = 0; i < 600; ++i) {
    if (present()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

// Whether the folder `dir` holds a started frames folder: ".a.homogen-XXXXXX/frame_0000.png".
bool frames_started(const fs::path& dir) {
  std::error_code error;
  for (const auto& item : fs::directory_iterator(dir, error))
    if (item.path().filename().string().rfind(".a.homogen-", 0) == 0 &&
        fs::exists(item.path() / "frame_0000.png", error))
      return true;
  return false;
}

// The command that runs a shell in a private mount namespace, where it may mount a tmpfs;
// empty where this machine cannot make one.
std::string full_disk_shell() {
  for (const char* unshare : {"unshare --mount", "unshare --mount --map-root-user"}) {
    const Run r = run({"/bin/sh", "-c",
                       std::string(unshare) + " /bin/sh -c 'd=$(mktemp -d) && mount -t tmpfs "
                                              "-o size=256k none \"$d\" && echo yes'"});
    if (r.out == "yes\n") return unshare;
  }
  return "";
}

}  // namespace

TEST_CASE("reliability: a full filesystem fails with exit 3 and leaves the old files") {
  const std::string unshare = full_disk_shell();
  if (unshare.empty())
    HOMOGEN_SKIP("mount-namespace", "no private mount namespace for a tmpfs here");
  // Inside the namespace: the old files, then a filler that leaves one 4 KiB page free:
  // room for a small plain still, none for its JSON or a captioned image.
  const std::string script =
      "d=$(mktemp -d) && mount -t tmpfs -o size=256k none \"$d\" && cd \"$d\" && "
      "printf old > a.png && printf old > a.gif && printf old > a.json && "
      "(cat /dev/zero > filler 2>/dev/null; true) && truncate -s -4096 filler && "
      "L=" +
      lesson(lesson_name) +
      " && "
      "$L --size 640x360 --out a.png; echo \"still $?\"; "
      "$L --size 640x360 --frames 3 --out a.png; echo \"animation $?\"; "
      "$L --size 64x36 --out b.png --json a.json --plain; echo \"json $?\"; "
      "cat a.png a.gif a.json; echo; ls -A";
  const Run r = run({"/bin/sh", "-c", unshare + " /bin/sh -c '" + script + "'"});
  INFO(r.out << r.err);
  CHECK(r.out.find("still 3\n") != std::string::npos);
  CHECK(r.out.find("animation 3\n") != std::string::npos);
  CHECK(r.out.find("json 3\n") != std::string::npos);
  CHECK(r.out.find("oldoldold\n") != std::string::npos);  // the old files, unchanged
  CHECK(r.out.find(".homogen-") == std::string::npos);    // no temporary left
  CHECK(r.out.find("b.png") == std::string::npos);
  const auto lines = r.err_lines();
  REQUIRE(lines.size() == 3);  // one line each
  CHECK(lines[0] == lesson_name + ": cannot write a.png: No space left on device");
  CHECK(lines[1].find("No space left on device") != std::string::npos);
  CHECK(lines[2] == lesson_name + ": cannot write a.json: No space left on device");
}

TEST_CASE("reliability: a write over ulimit -f fails with exit 3 naming the output") {
  TempDir dir;
  put(dir.path / "a.png", "old");
  const auto before = snapshot(dir.path);
  const Run r = run({"/bin/sh", "-c", "ulimit -f 2 && exec \"$@\"", "sh", lesson(lesson_name),
                     "--size", "640x360", "--out", (dir.path / "a.png").string()});
  CHECK(r.exit_code == 3);
  REQUIRE(r.err_lines().size() == 1);
  CHECK(r.err_lines()[0] ==
        lesson_name + ": cannot write " + (dir.path / "a.png").string() + ": File too large");
  CHECK(snapshot(dir.path) == before);
}

TEST_CASE("reliability: an animation never replaces a folder it did not write") {
  TempDir dir;
  fs::create_directories(dir.path / "notes" / "sub");
  put(dir.path / "notes" / "thesis.txt", "years of work");
  expect_refused(dir, {"--out", "notes.png", "--frames", "2"}, 3);
  fs::remove(dir.path / "notes" / "thesis.txt");  // an empty folder of the user's is too
  expect_refused(dir, {"--out", "notes.png", "--frames", "2"}, 3);
}

TEST_CASE("reliability: an animation replaces its own earlier frames") {
  TempDir dir;
  for (int frames : {4, 2}) {
    const Run r = run({lesson(lesson_name), "--size", "64x36", "--plain", "--frames",
                       std::to_string(frames), "--out", "a.png"},
                      dir.path.string());
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  }
  CHECK(fs::exists(dir.path / "a" / "frame_0001.png"));
  CHECK_FALSE(fs::exists(dir.path / "a" / "frame_0002.png"));  // the 4-frame run's, gone
}

TEST_CASE("reliability: outputs that collide or nest are refused before anything is written") {
  TempDir dir;
  fs::create_directory(dir.path / "k");
  put(dir.path / "k" / "x.json", "the user's");
  put(dir.path / "k.gif", "old");
  fs::create_directory(dir.path / "sb");
  const std::vector<std::vector<std::string>> cases = {
      {"--out", "same.png", "--json", "same.png"},
      {"--out", "./same.png", "--json", "sb/../same.png"},
      {"--out", "g.png", "--frames", "2", "--json", "g.gif"},
      {"--out", "k.png", "--frames", "2", "--json", "k/x.json"},
      {"--out", "h.png", "--frames", "2", "--json", "h"},
      {"--out", "sb/..png", "--frames", "2"},
      {"--out", "sb.png", "--frames", "2", "--json", "sb"}};
  for (const auto& args : cases) expect_refused(dir, args, 3);
}

TEST_CASE("reliability: --help and a failed run leave the current folder as it was") {
  TempDir dir;
  CHECK(expect_refused(dir, {"--help"}, 0).out.find("--out") != std::string::npos);
  expect_refused(dir, {"--samples", "64"}, 2);  // above GL_MAX_SAMPLES: out/ is not made
  expect_refused(dir, {"--device", "15"}, 5);
  expect_refused(dir, {"--t", "1e-400,0,0"}, 2);
  CHECK_FALSE(fs::exists(dir.path / "out"));
}

TEST_CASE("reliability: errors name the value exactly, on one line") {
  TempDir dir;
  CHECK(expect_refused(dir, {"--lang", "en\nhu"}, 2).err ==
        lesson_name + ": --lang: \"en\\nhu\" is not one of en|hu\n");
  CHECK(expect_refused(dir, {"--t", "1e-400,0,0"}, 2).err.find("out of the range") !=
        std::string::npos);
  CHECK(expect_refused(dir, {"--json", "--plain"}, 2).err.find("looks like an option") !=
        std::string::npos);
  expect_refused(dir, {"--out", ""}, 2);
  expect_refused(dir, {"--json", ""}, 2);
}

TEST_CASE("reliability: a file name of 254 bytes is written") {
  TempDir dir;
  const std::string name = std::string(250, 'n') + ".png";
  const Run r = run({lesson(lesson_name), "--size", "64x36", "--plain", "--out", name},
                    dir.path.string());
  CHECK_MESSAGE(r.exit_code == 0, r.err);
  CHECK(fs::exists(dir.path / name));
}

TEST_CASE("reliability: a signal halfway through an animation leaves no temporary") {
  for (const int signal : {SIGINT, SIGTERM, SIGHUP, SIGSEGV}) {
    TempDir dir;
    put(dir.path / "a.png", "old");
    put(dir.path / "a.gif", "old");
    const auto before = snapshot(dir.path);
    Started started({lesson(lesson_name), "--size", "640x360", "--frames", "600", "--out",
                     "a.png", "--json", "a.json"},
                    dir.path.string());
    REQUIRE(appears([&] { return frames_started(dir.path); }));
    kill(started.pid(), signal);
    const Run r = started.wait();
    INFO(strsignal(signal) << ": " << r.err);
    CHECK(r.exit_code == 128 + signal);  // as the shell reports a process the signal ended
    REQUIRE(r.err_lines().size() == 1);
    CHECK(r.err_lines()[0].rfind(lesson_name + ": ", 0) == 0);
    CHECK(r.err_lines()[0].find("no output was changed") != std::string::npos);
    CHECK(snapshot(dir.path) == before);
  }
}

TEST_CASE("reliability: what a SIGKILL leaves is named .NAME.homogen-XXXXXX, as documented") {
  TempDir dir;
  Started started(
      {lesson(lesson_name), "--size", "640x360", "--frames", "600", "--out", "a.png"},
      dir.path.string());
  REQUIRE(appears([&] { return frames_started(dir.path); }));
  kill(started.pid(), SIGKILL);
  started.wait();
  std::vector<std::string> left;
  for (const auto& item : fs::directory_iterator(dir.path))
    left.push_back(item.path().filename().string());
  std::sort(left.begin(), left.end());
  REQUIRE(left.size() == 2);  // the GIF and the frames folder, as temporaries
  CHECK(left[0].rfind(".a.gif.homogen-", 0) == 0);
  CHECK(left[1].rfind(".a.homogen-", 0) == 0);
  for (const std::string& name : left) CHECK(name.size() == name.find("homogen-") + 14);
}

TEST_CASE("reliability: 400 frames keep resident memory flat") {
  // Peak memory of a long animation against a short one: what a frame leaves behind
  // (a mesh, an image, GL objects) adds up over hundreds of frames.
  TempDir dir;
  long peak[2] = {0, 0};
  const int frames[2] = {40, 400};
  for (int i = 0; i < 2; ++i) {
    // --plain: captions need 640x360, where 400 frames take 12 s and their GIF alone
    // grows the peak by about the 16 MB allowed below.
    const Run r = run({lesson(lesson_name), "--size", "64x36", "--plain", "--frames",
                       std::to_string(frames[i]), "--out", "a.png"},
                      dir.path.string());
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    peak[i] = r.max_rss_kb;
  }
  INFO("peak resident memory: " << peak[0] << " kB for 40 frames, " << peak[1]
                                << " kB for 400");
#if defined(HOMOGEN_SANITIZED)
  // AddressSanitizer holds freed memory in quarantine (256 MB): peaks grow by design.
  MESSAGE("peak memory not compared under AddressSanitizer");
  return;
#endif
  CHECK(peak[1] < peak[0] + 16 * 1024);  // 16 MB: far less than 360 frames of anything
}
