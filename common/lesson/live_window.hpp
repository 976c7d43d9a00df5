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

  // The picture to show from now on, as window_pixels() gives it: uploaded into the
  // window's texture, from which it is copied to the window as it is.
  void show(int width, int height, const std::vector<unsigned char>& bgra);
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
};

// A picture as the window's own pixels hold it (llvmpipe, X11): BGRA, rows top first, so
// that the upload and the copy to the window are copies (LiveWindow::end_frame).
void window_pixels(const Image& picture, std::vector<unsigned char>& bgra);

}  // namespace hg
