// live_window.hpp: the window of --live: GLFW with an OpenGL 3.3 core context of its own,
// Dear ImGui on it, the input it gathered, and the picture shown under the controls.
#pragma once

#include "base/image.hpp"

#include <string>
#include <vector>

struct GLFWwindow;

namespace hg {

// What the window was asked since it last drew: input (ImGui settles in a frame or two
// after it, ocornut/imgui#1206), a new size, a key of the window's own.
struct LiveInput {
  int frames_to_draw = 3;
  std::vector<int> keys;  // GLFW_KEY_* pressed (not while a text field has the focus)
  std::vector<unsigned> characters;
};

class LiveWindow {
 public:
  // A window of width × height titled `title` (at HOMOGEN_LIVE_POSITION "X,Y" if set, as
  // PageDown leaves it), with ImGui's font at `ui_scale`. ContextError (exit 5) if the
  // display cannot be opened or gives no OpenGL 3.3 core context.
  LiveWindow(int width, int height, const std::string& title, float ui_scale);
  ~LiveWindow();
  LiveWindow(const LiveWindow&) = delete;
  LiveWindow& operator=(const LiveWindow&) = delete;

  GLFWwindow* handle() { return window_; }
  LiveInput& input() { return input_; }
  bool closing() const;
  void make_current();
  int width() const;  // the framebuffer's, in pixels
  int height() const;

  // The picture to show from now on: uploaded into the window's texture, rows turned
  // bottom-up as GL reads them, so that it is copied to the window as it is.
  void show(const Image& picture);
  // ImGui's frame begun, then ended; `draw`: the picture and the controls drawn, and
  // swapped onto the screen.
  void begin_frame();
  void end_frame(bool draw);

 private:
  struct GL;
  GLFWwindow* window_ = nullptr;
  LiveInput input_;
  GL* gl_ = nullptr;
  unsigned texture_ = 0, framebuffer_ = 0;  // the picture, as a read framebuffer too
  int texture_width_ = 0, texture_height_ = 0;
  std::vector<unsigned char> bgra_;  // the picture as uploaded: BGRA, bottom row first
};

}  // namespace hg
