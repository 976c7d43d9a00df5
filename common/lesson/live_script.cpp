// live_script.cpp: --live-script FILE, read and checked before the window opens.
#include "lesson/live_script.hpp"

#include "base/error.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <utility>

namespace hg {

namespace {

// The keys a script may press, by the names xdotool gives them (lower case).
constexpr std::pair<const char*, int> key_names[] = {{"s", GLFW_KEY_S},
                                                     {"p", GLFW_KEY_P},
                                                     {"l", GLFW_KEY_L},
                                                     {"h", GLFW_KEY_H},
                                                     {"f", GLFW_KEY_F},
                                                     {"q", GLFW_KEY_Q},
                                                     {"space", GLFW_KEY_SPACE},
                                                     {"left", GLFW_KEY_LEFT},
                                                     {"right", GLFW_KEY_RIGHT},
                                                     {"escape", GLFW_KEY_ESCAPE},
                                                     {"pagedown", GLFW_KEY_PAGE_DOWN},
                                                     {"pageup", GLFW_KEY_PAGE_UP},
                                                     {"f1", GLFW_KEY_F1}};

}  // namespace

LiveScript::LiveScript(const std::filesystem::path& file,
                       const std::vector<CommandLine::Binding*>& options)
    : file_(file) {
  std::ifstream in(file);
  if (!in)
    throw UsageError("--live-script: cannot read " + file.string() + ": " +
                     std::strerror(errno));
  std::string text;
  int number = 0;
  long last = 0;
  while (std::getline(in, text)) {
    ++number;
    const auto fail = [&](const std::string& what) {
      throw UsageError("--live-script " + file.string() + ":" + std::to_string(number) + ": " +
                       what);
    };
    std::istringstream words(text);
    std::string frame, verb, what;
    if (!(words >> frame) || frame[0] == '#') continue;
    LiveEvent event;
    event.line = number;
    try {
      event.frame = parse_int(frame, "FRAME", {0, 1e6});
    } catch (const UsageError& e) {
      fail(e.what());
    }
    if (event.frame < last) fail("frame " + frame + " comes before the line above's");
    last = event.frame;
    if (!(words >> verb >> what)) fail("expected FRAME key NAME or FRAME set OPTION VALUE");
    if (verb == "key") {
      if (what == "?" || what == "+" || what == "-") {
        event.kind = LiveEvent::Kind::character;
        event.character = static_cast<unsigned char>(what[0]);
      } else {
        event.kind = LiveEvent::Kind::key;
        for (const auto& [name, key] : key_names)
          if (what == name) event.key = key;
        if (!event.key) fail(in_quotes(what) + " is not a key of the window");
      }
      std::string more;
      if (words >> more) fail("a key takes no more than its name: " + in_quotes(more));
    } else if (verb == "set") {
      event.kind = LiveEvent::Kind::set;
      event.option = what;
      std::getline(words >> std::ws, event.value);
      while (!event.value.empty() && (event.value.back() == ' ' || event.value.back() == '\r'))
        event.value.pop_back();
      // The common options a window changes are checked here; a lesson's, as a control's
      // value is, when set (a refusal is shown in the window, as a control's is).
      try {
        if (what == "--lang")
          parse_choice(event.value, what, {"en", "hu"});
        else if (what == "--plain")
          parse_choice(event.value, what, {"on", "off"});
        else if (what == "--progress")
          parse_number(event.value, what, {0, 1});
        else if (std::none_of(options.begin(), options.end(),
                              [&](const auto* option) { return option->name == what; }))
          fail(in_quotes(what) + " is not an option the window can set");
      } catch (const UsageError& e) {
        if (std::string(e.what()).rfind("--live-script", 0) == 0) throw;
        fail(e.what());
      }
    } else {
      fail(in_quotes(verb) + " is neither key nor set");
    }
    events_.push_back(std::move(event));
  }
  if (in.bad())
    throw UsageError("--live-script: cannot read " + file.string() + ": " +
                     std::strerror(errno));
}

std::vector<LiveEvent> LiveScript::due(long frame) {
  std::vector<LiveEvent> now;
  while (next_ < events_.size() && events_[next_].frame <= frame)
    now.push_back(events_[next_++]);
  return now;
}

std::string LiveScript::where(const LiveEvent& event) const {
  return file_.string() + ":" + std::to_string(event.line);
}

}  // namespace hg
