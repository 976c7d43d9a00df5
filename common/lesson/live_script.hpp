// live_script.hpp: --live-script FILE: input for a live window read from a file, each
// event at a window frame, so that a run is the same every time (raylib's automation
// events are the model). The format (README, "Live in class"):
//   # a comment; blank lines are skipped
//   FRAME key NAME            s p l h f q space left right escape pagedown pageup f1 ? + -
//   FRAME set OPTION VALUE    a lesson option, --lang, --plain (on|off) or --progress,
//                             VALUE as the command line takes it
// FRAME is the window frame the event comes before (0: the first), never less than the
// line before's. The window does not wait for input while events are left.
#pragma once

#include "lesson/cli.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hg {

struct LiveEvent {
  enum class Kind { key, character, set };
  long frame = 0;             // the window frame it comes before
  int line = 0;               // in the file
  Kind kind = Kind::key;      //
  int key = 0;                // key: GLFW_KEY_*
  unsigned character = 0;     // character: '?', '+' or '-'
  std::string option, value;  // set
};

class LiveScript {
 public:
  LiveScript() = default;  // no events
  // Reads and checks `file` against the lesson's `options`: UsageError (exit 2)
  // "--live-script FILE:LINE: what", or "--live-script: cannot read FILE: why".
  LiveScript(const std::filesystem::path& file,
             const std::vector<CommandLine::Binding*>& options);

  bool pending() const { return next_ < events_.size(); }
  // The events due before window frame `frame`, in the file's order, each once.
  std::vector<LiveEvent> due(long frame);
  // "FILE:LINE", for a message about an event.
  std::string where(const LiveEvent& event) const;

 private:
  std::filesystem::path file_;
  std::vector<LiveEvent> events_;
  size_t next_ = 0;
};

}  // namespace hg
