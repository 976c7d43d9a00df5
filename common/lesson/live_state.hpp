// live_state.hpp: what a live window shows, which its controls, keys and script change.
#pragma once

#include "lesson/cli.hpp"

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>

namespace hg {

struct LiveState {
  using Clock = std::chrono::steady_clock;

  CommonOptions options;           // the command line's, then as changed (--lang, --plain)
  std::optional<double> progress;  // none: the still's own picture (the animation's end)
  bool playing = false;
  Clock::time_point last_frame;  // playing: when the progress last moved
  bool controls = true, show_keys = false, full_screen = false;
  // "Predict, then show": the animation's start without the panel, so that the class
  // guesses what the lesson's matrix will do before it is shown.
  bool predicting = false;
  bool dirty = true;   // the picture must be drawn again
  bool save = false;   // `s`: save the picture once it shows every change before it
  float ui_scale = 1;  // the controls' size (--ui-scale, + and -)
  std::string error;   // a refused value or a failed save, shown while the last picture stays
  std::map<const CommandLine::Binding*, std::string> edits;  // text fields being typed in

  // Sets an option as a control or the script does: its parser and the lesson's checks,
  // a refusal shown in `error` with the option as it was.
  std::function<void(CommandLine::Binding&, const std::string&)> apply;

  void play(bool on) {
    playing = on;
    last_frame = Clock::now();
    if (playing && !progress) progress = 0.0;
  }
  bool hungarian() const { return options.lang == "hu"; }
};

}  // namespace hg
