// The skeleton every lesson shares: options, then for each frame "compute the slide's
// quantities, draw them into views, fill the panel", then save. A lesson's main() declares
// its options and passes a draw function to Lesson::run, which owns the context, the
// render target, captions, images and JSON.
#pragma once

#include "base/error.hpp"
#include "base/image.hpp"
#include "base/text.hpp"
#include "draw/meshes.hpp"
#include "draw/palette.hpp"
#include "gl/offscreen.hpp"
#include "io/json.hpp"
#include "lesson/cli.hpp"
#include "lesson/frame.hpp"

#include <functional>
#include <string>
#include <vector>

namespace hg {

struct LessonInfo {
  std::string id;  // "01_translation": executable, default output and JSON name
  Text title;      // "Translation" / "Eltolás"
  Text formula;    // the slide formula in plain text, shown under the title
  Text summary;    // one line: English in --help and --about, both in --about=json
};

// One frame k drawn, read back and captioned: the picture and its numbers, with the box
// of each piece of text (the --json frame). A still or a live window's picture as an
// animation's frame; `panel` false leaves the panel out (a live window's prediction);
// `numbers` false builds no JSON (a live window shows only the picture).
struct Drawn {
  Image image;
  json::Value numbers;
};
Drawn draw_picture(const LessonInfo& info, const CommonOptions& options, int k, bool animated,
                   Renderer& renderer, Offscreen& target,
                   const std::function<void(Frame&)>& draw, bool panel = true,
                   bool numbers = true);

// A lesson is its command line (option() and flag() bind the lesson's own options to
// variables holding their defaults) plus run().
class Lesson : public CommandLine {
 public:
  explicit Lesson(LessonInfo info);

  // A check of the options together (e.g. --near < --far), run after parsing and before
  // any GL work; it throws UsageError, so bad values exit 2 even where GL is missing.
  void check(std::function<void()> rule) { checks_.push_back(std::move(rule)); }
  // One such rule: a UsageError saying `message` unless holds() ("--far: must be greater
  // than --near").
  void require(std::function<bool()> holds, std::string message) {
    check([holds = std::move(holds), message = std::move(message)] {
      if (!holds()) throw UsageError(message);
    });
  }

  // Parses argv, renders every frame, writes the image(s) and JSON, and returns the exit
  // code. Errors end here: one line "NN_name: what" on stderr, no output file touched.
  int run(int argc, char** argv, const std::function<void(Frame&)>& draw);

 private:
  // --live: the lesson in a window, its options as controls (live.cpp).
  int live(const CommonOptions& options, const std::function<void(Frame&)>& draw);

  LessonInfo info_;
  std::vector<std::function<void()>> checks_;
  std::string invoked_as_;  // argv[0], for the command a live window prints
};

}  // namespace hg
