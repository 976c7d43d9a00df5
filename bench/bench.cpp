// bench: where the time of a lesson goes, and how it compares with a reference program.
//
//   bench [--size WxH] [--frames N] [--runs N] [--lesson FILE] [--reference FILE]
//
// 1. Whole runs, as processes: the lesson's still (exec to PNG on disk), and its
//    --frames N animation once per kind of output (frames only, + GIF, + MP4, + both).
//    With --reference (the floor program of ../shared/reference/floor), its still
//    (--mode serial --frames 1 --no-gif) and its pipelined PNG sequence (--mode pipe
//    --workers 2 --no-gif) run too, alternated with the lesson's runs so that both see
//    the same machine. Medians over --runs, and the peak memory of the runs.
// 2. Stages, in this process: a lesson-like frame (nine airplanes, the caption band and
//    a two-matrix panel) through the lessons' own code, in milliseconds per frame: draw +
//    MSAA resolve + readback, captions, PNG, GIF, MP4, each stage on one thread.
// docs/performance.md has the figures and how they were taken. Wall-clock timing is
// fine here; the lessons themselves never read a clock.
#include "base/error.hpp"
#include "draw/captions.hpp"
#include "draw/meshes.hpp"
#include "draw/renderer.hpp"
#include "gl/context.hpp"
#include "gl/gl.hpp"
#include "gl/offscreen.hpp"
#include "io/output.hpp"
#include "lesson/cli.hpp"
#include "math/slides.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Milliseconds per frame of each stage, on a frame like a lesson's.
void time_stages(const hg::CommonOptions& options, int frames) {
  hg::GLContext context(options.backend, options.device);
  hg::Offscreen target(options.width, options.height, std::min(4, hg::max_samples()));
  hg::Renderer renderer;
  const hg::Viewport view{0, 0, options.width, options.height};
  const hg::Camera camera = hg::look_at({5.6, 3.9, 7.6}, {1.0, 0.55, 0.0}, view);

  // Written as a lesson writes, but never committed: the temporaries vanish at the end.
  const fs::path dir = fs::temp_directory_path();
  hg::Outputs scratch({{{"bench", dir / "bench.gif"}, {"bench", dir / "bench.mp4"}},
                       hg::OutputPath{"bench", dir / "bench-frames"},
                       {}});
  hg::Outputs::Animation gif = scratch.animation(dir / "bench.gif", 30);
  hg::Outputs::Animation mp4 = scratch.animation(dir / "bench.mp4", 30);
  double draw_ms = 0, caption_ms = 0, png_ms = 0, gif_ms = 0, mp4_ms = 0;
  for (int k = 0; k < frames; ++k) {
    auto start = Clock::now();
    target.bind();
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int i = 0; i < 9; ++i)
      renderer.draw(hg::mesh::airplane(),
                    slide::T({i % 3 * 1.5, 0.5, i / 3 * -1.5}) * slide::Ry(0.1 * k), camera,
                    glm::vec4(1.0f));
    hg::Image image = target.read_rgb();
    draw_ms += ms_since(start);

    start = Clock::now();
    hg::Caption caption{"00  Benchmark", "p' = M p", {}, {}};
    caption.panel.push_back({"M =", true, slide::Ry(0.1 * k), glm::vec3(0.0f)});
    caption.panel.push_back({"M^-1 =", true, slide::Ry(-0.1 * k), glm::vec3(0.0f)});
    hg::draw_caption(image, caption);
    caption_ms += ms_since(start);

    start = Clock::now();
    scratch.write_frame(k, image);
    png_ms += ms_since(start);

    start = Clock::now();
    gif.add(image);
    gif_ms += ms_since(start);

    start = Clock::now();
    mp4.add(image);
    mp4_ms += ms_since(start);
  }
  auto start = Clock::now();
  gif.close();
  gif_ms += ms_since(start);
  start = Clock::now();
  mp4.close();
  mp4_ms += ms_since(start);
  std::printf("Stages: %s, %dx%d, %d frames, %s\n", context.gl_renderer().c_str(),
              options.width, options.height, frames, context.backend_name().c_str());
  std::printf(
      "  ms per frame: draw+resolve+readback %.1f | captions %.1f | PNG %.1f | GIF %.1f | "
      "MP4 %.1f\n\n",
      draw_ms / frames, caption_ms / frames, png_ms / frames, gif_ms / frames, mp4_ms / frames);
}

// One command run to its end: seconds of wall time and the peak memory in MB.
struct Timed {
  double seconds, peak_mb;
};

Timed run(const std::vector<std::string>& command) {
  std::vector<char*> argv;
  for (const std::string& word : command) argv.push_back(const_cast<char*>(word.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;  // the programs' own output is not the benchmark's
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, 2, "/dev/null", O_WRONLY, 0);
  const auto start = Clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &quiet, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&quiet);
  if (spawned != 0) throw hg::UsageError(command[0] + ": cannot be run");
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const double seconds = ms_since(start) / 1000;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw hg::Error(hg::Exit::resource, command[0] + " failed (exit status " +
                                            std::to_string(WEXITSTATUS(status)) + ")");
  return {seconds, double(usage.ru_maxrss) / 1024.0};
}

struct Case {
  std::string name;
  std::vector<std::string> command;
  int compared_to = -1;  // the reference case it is measured against, if any
  double target = 0;     // the ratio it should stay within, or with none, its seconds
  std::vector<double> seconds;
  double peak_mb = 0;
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

void time_runs(std::vector<Case>& cases, int runs) {
  for (int r = 0; r < runs; ++r)
    for (Case& c : cases) {  // alternated: every case sees the machine as it is now
      const Timed t = run(c.command);
      c.seconds.push_back(t.seconds);
      c.peak_mb = std::max(c.peak_mb, t.peak_mb);
    }
  std::printf("Whole runs, median of %d (min, max), peak memory:\n", runs);
  for (const Case& c : cases) {
    const double m = median(c.seconds);
    std::printf("  %-34s %6.2f s (%.2f, %.2f) %5.0f MB", c.name.c_str(), m,
                *std::min_element(c.seconds.begin(), c.seconds.end()),
                *std::max_element(c.seconds.begin(), c.seconds.end()), c.peak_mb);
    if (c.compared_to >= 0) {
      const double ratio = m / median(cases[size_t(c.compared_to)].seconds);
      std::printf("  %.2fx the reference (target %.2fx): %s", ratio, c.target,
                  ratio <= c.target ? "met" : "MISSED");
    } else if (c.target > 0) {
      std::printf("  (target %.2f s): %s", c.target, m <= c.target ? "met" : "MISSED");
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    hg::CommandLine cli("bench", "time the stages of a lesson frame and whole lesson runs");
    std::string lesson = (fs::read_symlink("/proc/self/exe").parent_path().parent_path() /
                          "lessons" / "01_translation")
                             .string();
    std::string reference;
    int runs = 5;
    cli.option("--lesson", "FILE", "the lesson to run (default: 01_translation of this build)",
               [&lesson](std::string_view text) { lesson = text; });
    cli.option("--reference", "FILE",
               "the reference program (floor_egl) to compare with (default: none)",
               [&reference](std::string_view text) { reference = text; });
    cli.option("--runs", "N", "runs of each command (default 5, range [1, 50])",
               [&runs](std::string_view text) {
                 runs = hg::parse_int(text, "--runs", {1, 50});
               });
    const hg::CommonOptions options = cli.parse(argc, argv);
    if (options.help) return 0;
    const int frames = options.frames >= 2 ? options.frames : 120;

    // Everything the runs write goes into a folder of the benchmark's own, removed after.
    std::string folder = (fs::temp_directory_path() / "homogen-bench-XXXXXX").string();
    if (!mkdtemp(folder.data())) throw hg::UsageError("cannot make a folder in /tmp");
    const fs::path out = folder;
    const std::string size =
                          std::to_string(options.width) + "x" + std::to_string(options.height),
                      n = std::to_string(frames);
    std::vector<Case> cases;
    const auto add = [&](std::string name, std::vector<std::string> command, int compared_to,
                         double target) {
      cases.push_back({std::move(name), std::move(command), compared_to, target, {}, 0});
      return int(cases.size()) - 1;
    };
    const auto animation = [&](const char* anim) {
      return std::vector<std::string>{lesson,     "--size", size,
                                      "--frames", n,        "--anim",
                                      anim,       "--out",  (out / "animation.png").string()};
    };
    int still = -1, sequence = -1;
    if (!reference.empty()) {
      still = add("reference still",
                  {reference, "--mode", "serial", "--frames", "1", "--no-gif", "--size", size,
                   "--out", (out / "floor").string()},
                  -1, 0);
      sequence = add("reference " + n + " PNGs (pipe, 2 workers)",
                     {reference, "--mode", "pipe", "--workers", "2", "--frames", n, "--no-gif",
                      "--size", size, "--out", (out / "floor").string()},
                     -1, 0);
    }
    // Words: no image library, no GL (encoders.hpp); a bad option exits 2.
    add("lesson --help", {lesson, "--help"}, -1, 0.05);
    add("lesson --about=json", {lesson, "--about=json"}, -1, 0.05);
    add("lesson still", {lesson, "--size", size, "--out", (out / "still.png").string()}, still,
        0.6);
    add("lesson " + n + " PNGs (--anim none)", animation("none"), sequence, 1.15);
    add("lesson " + n + " PNGs + GIF (default)", animation("gif"), sequence, 2.0);
    add("lesson " + n + " PNGs + MP4", animation("mp4"), sequence, 2.0);
    add("lesson " + n + " PNGs + GIF + MP4", animation("gif,mp4"), sequence, 2.0);
    std::printf("Lesson: %s\n", lesson.c_str());
    if (!reference.empty()) std::printf("Reference: %s\n", reference.c_str());
    try {
      time_runs(cases, runs);
    } catch (...) {
      fs::remove_all(out);
      throw;
    }
    fs::remove_all(out);
    // After the runs: a child's peak memory counts this process's at the time it started,
    // which is small only before a GL context is made here.
    time_stages(options, std::max(frames / 4, 20));
    return 0;
  } catch (const hg::Error& e) {
    std::cerr << "bench: " << e.what() << "\n";
    return int(e.code);
  }
}
