// live_keys.cpp: the keys of a live window's own.
#include "lesson/live_keys.hpp"

#include "lesson/live_controls.hpp"  // set_ui_scale

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

namespace hg {

namespace {

namespace fs = std::filesystem;

// The lessons beside this one, in order: NN_name programs in the same folder.
std::vector<fs::path> sibling_lessons(const fs::path& self) {
  std::error_code error;
  std::vector<fs::path> lessons;
  for (const auto& item : fs::directory_iterator(self.parent_path(), error)) {
    const std::string name = item.path().filename().string();
    if (name.size() > 3 && std::isdigit(name[0]) && std::isdigit(name[1]) && name[2] == '_' &&
        name.find('.') == std::string::npos && item.is_regular_file(error) &&
        access(item.path().c_str(), X_OK) == 0)
      lessons.push_back(item.path());
  }
  std::sort(lessons.begin(), lessons.end());
  return lessons;
}

// The next (or previous) lesson in this process, in this window's place and size; back
// here only if it cannot be started.
void open_beside(LiveState& state, LiveWindow& window, bool next) {
  std::error_code ignored;
  const fs::path self = fs::read_symlink("/proc/self/exe", ignored);
  const std::vector<fs::path> lessons = sibling_lessons(self);
  const auto here = std::find(lessons.begin(), lessons.end(), self);
  if (here == lessons.end()) return;
  const size_t n = lessons.size(), at = size_t(here - lessons.begin());
  const fs::path other = lessons[(at + (next ? 1 : n - 1)) % n];
  int x = 0, y = 0;
  glfwGetWindowPos(window.handle(), &x, &y);
  setenv("HOMOGEN_LIVE_POSITION", (std::to_string(x) + "," + std::to_string(y)).c_str(), 1);
  std::vector<std::string> words = {
      other.string(), "--live",
      "--size",       std::to_string(window.width()) + "x" + std::to_string(window.height()),
      "--lang",       state.options.lang};
  if (state.options.plain) words.push_back("--plain");
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  std::cout.flush();
  execv(argv[0], argv.data());
  state.error = "cannot open " + other.string();
}

void toggle_full_screen(LiveState& state, LiveWindow& window) {
  static int windowed[4] = {0, 0, 1280, 720};  // the place and size to go back to
  GLFWwindow* handle = window.handle();
  state.full_screen = !state.full_screen;
  if (state.full_screen) {
    glfwGetWindowPos(handle, &windowed[0], &windowed[1]);
    glfwGetWindowSize(handle, &windowed[2], &windowed[3]);
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (mode)
      glfwSetWindowMonitor(handle, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    glfwSetWindowMonitor(handle, nullptr, windowed[0], windowed[1], windowed[2], windowed[3],
                         0);
  }
}

}  // namespace

void press_key(LiveState& state, LiveWindow& window, int key) {
  const double frame_step = 1.0 / 59;  // a frame of the 60-frame animation
  switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: glfwSetWindowShouldClose(window.handle(), 1); break;
    case GLFW_KEY_S:
      if (state.predicting)  // the hidden panel has no headless command
        state.error = state.hungarian() ? "előbb p: a tipp képe nem menthető"
                                        : "p first: a prediction's picture is not saved";
      else
        state.save = true;
      break;
    case GLFW_KEY_P:
      state.predicting = !state.predicting;
      state.playing = false;
      state.dirty = true;
      break;
    case GLFW_KEY_L:
      state.options.lang = state.hungarian() ? "en" : "hu";
      state.dirty = true;
      break;
    case GLFW_KEY_H: state.controls = !state.controls; break;
    case GLFW_KEY_SPACE: state.play(!state.playing); break;
    case GLFW_KEY_LEFT:
    case GLFW_KEY_RIGHT:
      state.playing = false;
      state.progress = std::clamp(
          state.progress.value_or(1.0) + (key == GLFW_KEY_LEFT ? -1 : 1) * frame_step, 0.0,
          1.0);
      state.dirty = true;
      break;
    case GLFW_KEY_F1: state.show_keys = !state.show_keys; break;
    case GLFW_KEY_F: toggle_full_screen(state, window); break;
    case GLFW_KEY_PAGE_DOWN:
    case GLFW_KEY_PAGE_UP: open_beside(state, window, key == GLFW_KEY_PAGE_DOWN); break;
    default: break;
  }
}

void type_character(LiveState& state, unsigned character) {
  if (character == '?') state.show_keys = !state.show_keys;
  if (character == '+' || character == '-') {
    state.ui_scale =
        std::clamp(state.ui_scale + (character == '+' ? 0.25f : -0.25f), 0.75f, 3.0f);
    set_ui_scale(state.ui_scale);
  }
}

}  // namespace hg
