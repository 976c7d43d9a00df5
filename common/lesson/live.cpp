// --live: the lesson in a window (GLFW, X11), its options as controls (Dear ImGui).
//
// The picture is the headless still's: draw_picture() draws it in the lesson's own GL
// context into the same offscreen target, reads it back and captions it, exactly as for
// a PNG; the window only shows that image, one image pixel on one window pixel, under
// the controls (which never enter the picture). So `s` saves the very pixels a headless
// run of the printed command writes.
//
// The window waits for input (glfwWaitEvents) and draws nothing while nothing changes;
// playing, it draws at most --fps frames a second (Xvfb and some drivers ignore vsync).
#include "base/error.hpp"
#include "draw/layout.hpp"
#include "draw/renderer.hpp"
#include "gl/context.hpp"
#include "io/output.hpp"
#include "lesson/lesson.hpp"
#include "lesson/live_controls.hpp"
#include "lesson/live_keys.hpp"
#include "lesson/live_pictures.hpp"
#include "lesson/live_save.hpp"
#include "lesson/live_script.hpp"
#include "lesson/live_window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

namespace hg {

namespace {

namespace fs = std::filesystem;
using Clock = LiveState::Clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// For bench (HOMOGEN_LIVE_STATS set): how long each picture and each window frame took
// while playing, and how many were drawn in all; printed on stderr at the end.
struct Stats {
  std::vector<double> picture_ms, frame_ms;
  long pictures = 0, window_frames = 0;

  void print() const {
    const auto at = [](std::vector<double> ms, double share) {
      std::sort(ms.begin(), ms.end());
      return ms.empty() ? 0.0 : ms[size_t(share * double(ms.size() - 1))];
    };
    std::fprintf(
        stderr,
        "live: %ld pictures, %ld window frames; playing, %zu pictures: median %.1f ms, "
        "95th percentile %.1f ms; %zu window frames: median %.1f ms, 95th percentile "
        "%.1f ms\n",
        pictures, window_frames, picture_ms.size(), at(picture_ms, 0.5), at(picture_ms, 0.95),
        frame_ms.size(), at(frame_ms, 0.5), at(frame_ms, 0.95));
  }
};

}  // namespace

int Lesson::live(const CommonOptions& given, const std::function<void(Frame&)>& draw) {
  // A script's mistakes are the command line's: exit 2 before anything opens.
  LiveScript script =
      given.live_script ? LiveScript(*given.live_script, lesson_options()) : LiveScript();
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw ContextError("--live needs a display: DISPLAY (or WAYLAND_DISPLAY) is not set");
  const fs::path out_dir = given.out.parent_path();
  if (!given.out_is_default && !out_dir.empty() && !fs::is_directory(out_dir))
    throw OutputError("cannot write " + given.out.string() + ": no directory " +
                      out_dir.string());

  // The lesson's own context first, on the pictures' thread: its failure is the same
  // exit 5 as a still's.
  LivePictures pictures(info_, given, draw, [] { glfwPostEmptyEvent(); });

  LiveState state;
  state.options = given;
  state.progress = given.progress;
  state.ui_scale = float(given.ui_scale);
  // A refusal (the option's parser, or a check of the options together) puts the option
  // back and is shown.
  state.apply = [&](Binding& option, const std::string& text) {
    pictures.wait();  // the picture in flight reads the lesson's options
    const std::string before = option.current();
    try {
      option.assign(text);
      option.given = text;
      for (const auto& rule : checks_) rule();
      state.error.clear();
      state.dirty = true;
    } catch (const std::exception& refused) {
      state.error = one_line(refused.what());
      try {
        if (option.control != Control::text || !before.empty()) option.assign(before);
      } catch (const std::exception&) {
      }
    }
  };
  const auto title = [this](const std::string& lang) {
    return info_.id + " — " + info_.title.in(lang);
  };
  std::string titled = given.lang;  // the language of the window's title
  LiveWindow window(given.width, given.height, title(titled), state.ui_scale);
  LiveInput& input = window.input();
  // The picture in flight finished before the window closes, however the loop ends: its
  // thread wakes the window when done, and must not once the window is gone.
  struct Settle {
    LivePictures& pictures;
    ~Settle() { pictures.wait(); }
  } settle{pictures};

  Image picture;       // the last drawn
  bool drawn = false;  // the last picture asked for was drawn (else a save would mislead)
  glm::ivec2 requested = {0, 0};  // the size of the last picture asked for
  int saved = 0;
  long frame = 0;                                   // window frames drawn: a script's clock
  const double fps = given.fps, length = 60 / fps;  // a 60-frame animation at --fps
  Stats stats;
  while (!window.closing()) {
    if (script.pending()) {
      glfwPollEvents();
    } else if (state.playing) {  // wait for the next frame at --fps at most
      const double wait =
          1 / fps - std::chrono::duration<double>(Clock::now() - state.last_frame).count();
      if (wait > 0)
        glfwWaitEventsTimeout(wait);
      else
        glfwPollEvents();
    } else if (input.frames_to_draw > 0) {
      glfwPollEvents();
    } else {
      glfwWaitEvents();
    }
    if (window.closing()) break;
    const Clock::time_point frame_start = Clock::now();  // after the wait
    if (state.playing) {
      const Clock::time_point now = Clock::now();
      const double step =
          std::chrono::duration<double>(now - state.last_frame).count() / length;
      if (given.live_script) {  // a frame of the animation each window frame: reproducible
        state.progress = std::fmod(std::round(state.progress.value_or(0) * 59) + 1, 60) / 59;
        state.last_frame = now;
        state.dirty = true;
      } else if (step >= 1 / (fps * length) * 0.999) {
        state.progress = std::fmod(state.progress.value_or(0) + step, 1.0);
        state.last_frame = now;
        state.dirty = true;
      }
    }

    for (const LiveEvent& event : script.due(frame)) {
      if (event.kind == LiveEvent::Kind::key) input.keys.push_back(event.key);
      if (event.kind == LiveEvent::Kind::character) input.characters.push_back(event.character);
      if (event.kind != LiveEvent::Kind::set) continue;
      state.dirty = true;
      if (event.option == "--lang") {
        state.options.lang = event.value;
      } else if (event.option == "--plain") {
        state.options.plain = event.value == "on";
      } else if (event.option == "--progress") {
        state.progress = std::strtod(event.value.c_str(), nullptr), state.playing = false;
      } else {
        for (Binding* option : lesson_options())
          if (option->name == event.option) state.apply(*option, event.value);
        if (!state.error.empty())
          std::cerr << info_.id << ": " << script.where(event) << ": " << state.error << "\n";
      }
    }
    for (int key : input.keys) press_key(state, window, key);
    for (unsigned c : input.characters) type_character(state, c);
    input.keys.clear();
    input.characters.clear();
    if (state.options.lang != titled) {
      titled = state.options.lang;
      glfwSetWindowTitle(window.handle(), title(titled).c_str());
    }
    if (script.pending()) input.frames_to_draw = std::max(input.frames_to_draw, 1);

    window.begin_frame();
    const int width = window.width(), height = window.height();
    if (state.controls) draw_controls(state, info_.id, lesson_options(), width, height);
    if (state.show_keys) draw_keys_help(state, width, height);

    // The picture, drawn again only when something changed it, on the pictures' thread
    // while this one presents the last.
    const glm::ivec2 drawn_in = {std::max(width, 16), std::max(height, 16)};
    const glm::ivec2 size =
        state.options.plain ? drawn_in : captions_size(drawn_in.x, drawn_in.y);
    const auto receive = [&] {
      std::optional<LivePictures::Result> result = pictures.take();
      if (!result) return;
      drawn = result->error.empty();
      if (drawn) {
        picture = std::move(result->image);
        window.show(picture.width, picture.height, result->bgra);
        ++stats.pictures;
        if (state.playing) stats.picture_ms.push_back(result->ms);
      } else {
        state.error = result->error;
      }
      input.frames_to_draw = std::max(input.frames_to_draw, 1);
    };
    const auto request = [&] {
      LivePictures::Job job{state.options, !state.predicting};
      job.options.width = size.x, job.options.height = size.y;
      job.options.progress = state.predicting ? std::optional<double>(0.0) : state.progress;
      state.options.width = size.x, state.options.height = size.y;  // for the command
      pictures.draw(std::move(job));
      requested = size;
      state.dirty = false;
    };
    receive();
    const bool changed = state.dirty || size != requested;
    if (width > 0 && height > 0 && changed && !pictures.busy()) request();
    if (state.save) {  // once the picture shows every change before the key
      state.save = false;
      pictures.wait();
      receive();
      if (state.dirty || size != requested) {
        request();
        pictures.wait();
        receive();
      }
      if (drawn)
        save_picture(picture, info_.id, still_command(invoked_as_, state, lesson_options()),
                     state, &saved);
      else
        std::cerr << info_.id << ": not saved: " << state.error << "\n";
    }

    // Playing, a frame is drawn when a new picture has come (receive asks for it).
    const bool draw_window = input.frames_to_draw > 0;
    window.end_frame(draw_window);
    if (draw_window) {
      ++frame;
      ++stats.window_frames;
      if (state.playing) stats.frame_ms.push_back(ms_since(frame_start));
      --input.frames_to_draw;
    }
  }
  if (std::getenv("HOMOGEN_LIVE_STATS")) stats.print();
  return 0;
}

}  // namespace hg
