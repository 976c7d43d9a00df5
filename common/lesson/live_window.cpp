// live_window.cpp: the window of --live (GLFW, X11; EGL for its context), Dear ImGui on it.
#include "lesson/live_window.hpp"

#include "base/error.hpp"
#include "gl/context.hpp"            // ContextError
#include "lesson/live_controls.hpp"  // set_ui_scale

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace hg {

namespace {

std::string glfw_error;  // the last one GLFW reported, for the exit-5 line
void on_glfw_error(int, const char* what) { glfw_error = what ? what : "unknown"; }

LiveInput& input_of(GLFWwindow* window) {
  return *static_cast<LiveInput*>(glfwGetWindowUserPointer(window));
}

constexpr unsigned gl_texture_2d = 0x0DE1, gl_rgba = 0x1908, gl_bgra = 0x80E1,
                   gl_unsigned_byte = 0x1401, gl_nearest = 0x2600, gl_linear = 0x2601,
                   gl_min_filter = 0x2801, gl_mag_filter = 0x2800, gl_read_framebuffer = 0x8CA8,
                   gl_draw_framebuffer = 0x8CA9, gl_color_attachment0 = 0x8CE0,
                   gl_color_buffer_bit = 0x4000;

}  // namespace

// The window context's few GL calls, from GLFW (the lesson's own pointers may be OSMesa's).
struct LiveWindow::GL {
  void(APIENTRY* GenTextures)(int, unsigned*);
  void(APIENTRY* DeleteTextures)(int, const unsigned*);
  void(APIENTRY* BindTexture)(unsigned, unsigned);
  void(APIENTRY* TexParameteri)(unsigned, unsigned, int);
  void(APIENTRY* TexImage2D)(unsigned, int, int, int, int, int, unsigned, unsigned,
                             const void*);
  void(APIENTRY* TexSubImage2D)(unsigned, int, int, int, int, int, unsigned, unsigned,
                                const void*);
  void(APIENTRY* GenFramebuffers)(int, unsigned*);
  void(APIENTRY* DeleteFramebuffers)(int, const unsigned*);
  void(APIENTRY* BindFramebuffer)(unsigned, unsigned);
  void(APIENTRY* FramebufferTexture2D)(unsigned, unsigned, unsigned, unsigned, int);
  void(APIENTRY* BlitFramebuffer)(int, int, int, int, int, int, int, int, unsigned, unsigned);
  void(APIENTRY* Viewport)(int, int, int, int);
  void(APIENTRY* ClearColor)(float, float, float, float);
  void(APIENTRY* Clear)(unsigned);

  GL() {
    load(GenTextures, "glGenTextures");
    load(DeleteTextures, "glDeleteTextures");
    load(BindTexture, "glBindTexture");
    load(TexParameteri, "glTexParameteri");
    load(TexImage2D, "glTexImage2D");
    load(TexSubImage2D, "glTexSubImage2D");
    load(GenFramebuffers, "glGenFramebuffers");
    load(DeleteFramebuffers, "glDeleteFramebuffers");
    load(BindFramebuffer, "glBindFramebuffer");
    load(FramebufferTexture2D, "glFramebufferTexture2D");
    load(BlitFramebuffer, "glBlitFramebuffer");
    load(Viewport, "glViewport");
    load(ClearColor, "glClearColor");
    load(Clear, "glClear");
  }
  template <typename F>
  static void load(F& function, const char* name) {
    function = reinterpret_cast<F>(glfwGetProcAddress(name));
    if (!function) throw ContextError(std::string("--live: the window's GL has no ") + name);
  }
};

LiveWindow::LiveWindow(int width, int height, const std::string& title, float ui_scale) {
  unsetenv("EGL_PLATFORM");  // "device" would make GLFW's window fail (GLFW error 65542)
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) throw ContextError("--live: the display cannot be opened: " + glfw_error);
  glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw ContextError("--live: this display gives no OpenGL 3.3 window: " + glfw_error);
  }
  if (const char* at = std::getenv("HOMOGEN_LIVE_POSITION")) {  // from PageDown / PageUp
    int x = 0, y = 0;
    if (std::sscanf(at, "%d,%d", &x, &y) == 2) glfwSetWindowPos(window_, x, y);
  }
  glfwSetWindowUserPointer(window_, &input_);
  // Before ImGui's own callbacks, which call these after theirs.
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
    LiveInput& e = input_of(w);
    e.frames_to_draw = 3;
    if (action != GLFW_RELEASE && !ImGui::GetIO().WantTextInput) e.keys.push_back(key);
  });
  glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned c) {
    LiveInput& e = input_of(w);
    e.frames_to_draw = 3;
    if (!ImGui::GetIO().WantTextInput) e.characters.push_back(c);
  });
  glfwSetCursorPosCallback(
      window_, [](GLFWwindow* w, double, double) { input_of(w).frames_to_draw = 3; });
  glfwSetMouseButtonCallback(
      window_, [](GLFWwindow* w, int, int, int) { input_of(w).frames_to_draw = 3; });
  glfwSetScrollCallback(window_,
                        [](GLFWwindow* w, double, double) { input_of(w).frames_to_draw = 3; });
  glfwSetFramebufferSizeCallback(
      window_, [](GLFWwindow* w, int, int) { input_of(w).frames_to_draw = 3; });
  glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) { input_of(w).frames_to_draw = 3; });
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);  // no tearing on a real display; the loop paces itself too
  try {
    gl_ = new GL;
  } catch (...) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw;
  }
  gl_->GenTextures(1, &texture_);
  gl_->GenFramebuffers(1, &framebuffer_);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  set_ui_scale(ui_scale);
}

LiveWindow::~LiveWindow() {
  glfwMakeContextCurrent(window_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  gl_->DeleteFramebuffers(1, &framebuffer_);
  gl_->DeleteTextures(1, &texture_);
  delete gl_;
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool LiveWindow::closing() const { return glfwWindowShouldClose(window_); }
void LiveWindow::make_current() { glfwMakeContextCurrent(window_); }

int LiveWindow::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}
int LiveWindow::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

void window_pixels(const Image& picture, std::vector<unsigned char>& bgra) {
  const int w = picture.width, h = picture.height;
  bgra.resize(size_t(w) * size_t(h) * 4);
  for (int y = 0; y < h; ++y) {
    const unsigned char* from = picture.at(0, y);
    unsigned char* to = bgra.data() + size_t(y) * size_t(w) * 4;
    for (int x = 0; x < w; ++x, from += 3, to += 4)
      to[0] = from[2], to[1] = from[1], to[2] = from[0], to[3] = 255;
  }
}

void LiveWindow::show(int w, int h, const std::vector<unsigned char>& bgra) {
  make_current();
  gl_->BindTexture(gl_texture_2d, texture_);
  if (w != texture_width_ || h != texture_height_) {
    gl_->TexParameteri(gl_texture_2d, gl_min_filter, int(gl_linear));
    gl_->TexParameteri(gl_texture_2d, gl_mag_filter, int(gl_linear));
    gl_->TexImage2D(gl_texture_2d, 0, int(gl_rgba), w, h, 0, gl_bgra, gl_unsigned_byte,
                    bgra.data());
    gl_->BindFramebuffer(gl_read_framebuffer, framebuffer_);
    gl_->FramebufferTexture2D(gl_read_framebuffer, gl_color_attachment0, gl_texture_2d,
                              texture_, 0);
    gl_->BindFramebuffer(gl_read_framebuffer, 0);
    texture_width_ = w, texture_height_ = h;
  } else {
    gl_->TexSubImage2D(gl_texture_2d, 0, 0, 0, w, h, gl_bgra, gl_unsigned_byte, bgra.data());
  }
}

void LiveWindow::begin_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void LiveWindow::end_frame(bool draw) {
  ImGui::Render();
  if (!draw) return;
  make_current();
  const int w = width(), h = height();
  gl_->Viewport(0, 0, w, h);
  // The picture fills the window: pixel for pixel, or scaled below the captions' sizes.
  const bool same = texture_width_ == w && texture_height_ == h;
  if (!same || texture_width_ == 0) {
    gl_->ClearColor(0.2f, 0.2f, 0.2f, 1);
    gl_->Clear(gl_color_buffer_bit);
  }
  if (texture_width_ > 0) {
    gl_->BindFramebuffer(gl_read_framebuffer, framebuffer_);
    gl_->BindFramebuffer(gl_draw_framebuffer, 0);
    // Rows top first in the texture, turned over here: a window's own pixels are stored top
    // first too, so that the blit is a plain copy (llvmpipe: no shader drawn).
    gl_->BlitFramebuffer(0, texture_height_, texture_width_, 0, 0, 0, w, h, gl_color_buffer_bit,
                         same ? gl_nearest : gl_linear);
    gl_->BindFramebuffer(gl_read_framebuffer, 0);
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(window_);
}

}  // namespace hg
