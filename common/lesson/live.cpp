// --live: the lesson in a window (GLFW, X11), its options as controls (Dear ImGui).
//
// The picture is the headless still's: draw_picture() draws it in the lesson's own GL
// context into the same offscreen target, reads it back and captions it, exactly as for
// a PNG; the window only shows that image, one image pixel on one window pixel, as a
// texture under the controls (which never enter the picture). So `s` saves the very
// pixels a headless run of the printed command writes.
//
// The window waits for input (glfwWaitEvents) and draws nothing while nothing changes;
// playing, it draws at most --fps frames a second (Xvfb and some drivers ignore vsync).
#include "base/error.hpp"
#include "draw/layout.hpp"
#include "draw/renderer.hpp"
#include "gl/context.hpp"
#include "io/encoders.hpp"
#include "io/output.hpp"
#include "lesson/lesson.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

namespace hg {

namespace {

namespace fs = std::filesystem;

// The window context's few GL calls, from GLFW (the lesson's own pointers may be OSMesa's).
struct WindowGL {
  void(APIENTRY* GenTextures)(int, unsigned*);
  void(APIENTRY* BindTexture)(unsigned, unsigned);
  void(APIENTRY* TexParameteri)(unsigned, unsigned, int);
  void(APIENTRY* TexImage2D)(unsigned, int, int, int, int, int, unsigned, unsigned,
                             const void*);
  void(APIENTRY* PixelStorei)(unsigned, int);
  void(APIENTRY* Viewport)(int, int, int, int);
  void(APIENTRY* ClearColor)(float, float, float, float);
  void(APIENTRY* Clear)(unsigned);

  WindowGL() {
    const auto get = [](const char* name) { return glfwGetProcAddress(name); };
    GenTextures = reinterpret_cast<decltype(GenTextures)>(get("glGenTextures"));
    BindTexture = reinterpret_cast<decltype(BindTexture)>(get("glBindTexture"));
    TexParameteri = reinterpret_cast<decltype(TexParameteri)>(get("glTexParameteri"));
    TexImage2D = reinterpret_cast<decltype(TexImage2D)>(get("glTexImage2D"));
    PixelStorei = reinterpret_cast<decltype(PixelStorei)>(get("glPixelStorei"));
    Viewport = reinterpret_cast<decltype(Viewport)>(get("glViewport"));
    ClearColor = reinterpret_cast<decltype(ClearColor)>(get("glClearColor"));
    Clear = reinterpret_cast<decltype(Clear)>(get("glClear"));
  }
};
constexpr unsigned gl_texture_2d = 0x0DE1, gl_rgb = 0x1907, gl_unsigned_byte = 0x1401,
                   gl_nearest = 0x2600, gl_linear = 0x2601, gl_min_filter = 0x2801,
                   gl_mag_filter = 0x2800, gl_unpack_alignment = 0x0CF5,
                   gl_color_buffer_bit = 0x4000;

std::string glfw_error;  // the last one GLFW reported, for the exit-5 line
void on_glfw_error(int, const char* what) { glfw_error = what ? what : "unknown"; }

// A word as a POSIX shell reads it back: bare when safe, else in single quotes.
std::string shell_word(const std::string& word) {
  const bool bare = !word.empty() && word.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-+=.,/:@%") == std::string::npos;
  if (bare) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// What the window asked for since it last drew: input (ImGui settles in a frame or two
// after it, ocornut/imgui#1206), a new size, a key of the window's own.
struct Events {
  int frames_to_draw = 3;
  std::vector<int> keys;  // GLFW_KEY_* pressed (not while a text field has the focus)
  std::vector<unsigned> characters;
};
Events* events_of(GLFWwindow* window) {
  return static_cast<Events*>(glfwGetWindowUserPointer(window));
}

// The lessons beside this one, in order: NN_name programs in the same folder.
std::vector<fs::path> sibling_lessons() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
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

// Dear ImGui's font and sizes at `scale`: DejaVu Sans with the glyphs of Hungarian and of
// the slides (ő ű, φ θ, × −, ∪ ∘ ′).
void set_ui_scale(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  static const ImWchar ranges[] = {0x0020, 0x00FF, 0x0100, 0x017F, 0x0370,
                                   0x03FF, 0x2000, 0x206F, 0x2070, 0x209F,
                                   0x2190, 0x21FF, 0x2200, 0x22FF, 0};
  if (!io.Fonts->AddFontFromFileTTF("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                    15.0f * scale, nullptr, ranges))
    io.Fonts->AddFontDefault();
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  ImGuiStyle style;
  ImGui::StyleColorsLight(&style);
  style.Alpha = 0.94f;
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
}

constexpr const char* keys_help =
    "s  save the picture (and print the command that renders it)\n"
    "p  predict, then show: the start, without the panel, until p again\n"
    "l  caption language: English / magyar\n"
    "h  hide or show the controls\n"
    "Space  play or pause the animation;  Left / Right  step it\n"
    "f  full screen\n"
    "PageDown / PageUp  the next or previous lesson\n"
    "+ / -  larger or smaller controls\n"
    "? or F1  these keys;  q or Escape  quit";
constexpr const char* keys_help_hu =
    "s  a kép mentése (és a parancs, amely ugyanezt rajzolja)\n"
    "p  előbb tippelj, aztán nézd: a kezdet, a panel nélkül, amíg újra p\n"
    "l  a feliratok nyelve: English / magyar\n"
    "h  a vezérlők elrejtése vagy megjelenítése\n"
    "Szóköz  az animáció lejátszása vagy megállítása;  Bal / Jobb  léptetés\n"
    "f  teljes képernyő\n"
    "PageDown / PageUp  a következő vagy az előző lecke\n"
    "+ / -  nagyobb vagy kisebb vezérlők\n"
    "? vagy F1  ezek a billentyűk;  q vagy Escape  kilépés";

}  // namespace

int Lesson::live(const CommonOptions& given, const std::function<void(Frame&)>& draw) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw ContextError("--live needs a display: DISPLAY (or WAYLAND_DISPLAY) is not set");
  const fs::path out_dir = given.out.parent_path();
  if (!given.out_is_default && !out_dir.empty() && !fs::is_directory(out_dir))
    throw OutputError("cannot write " + given.out.string() + ": no directory " +
                      out_dir.string());

  // The lesson's own context first: its failure is the same exit 5 as a still's.
  GLContext context(given.backend, given.device);
  const int samples =
      given.samples_given ? given.samples : std::min(given.samples, max_samples());
  Renderer renderer;
  std::optional<Offscreen> target;  // the encoders load at the first `s` (encoders.hpp)

  unsetenv("EGL_PLATFORM");  // "device" would make GLFW's window fail (GLFW error 65542)
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) throw ContextError("--live: the display cannot be opened: " + glfw_error);
  struct Terminate {
    ~Terminate() { glfwTerminate(); }
  } terminate;
  glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
  CommonOptions options = given;
  const std::string title = info_.id + " — " + info_.title.in(options.lang);
  GLFWwindow* window =
      glfwCreateWindow(options.width, options.height, title.c_str(), nullptr, nullptr);
  if (!window)
    throw ContextError("--live: this display gives no OpenGL 3.3 window: " + glfw_error);
  if (const char* at = std::getenv("HOMOGEN_LIVE_POSITION")) {  // from PageDown / PageUp
    int x = 0, y = 0;
    if (std::sscanf(at, "%d,%d", &x, &y) == 2) glfwSetWindowPos(window, x, y);
  }
  Events events;
  glfwSetWindowUserPointer(window, &events);
  // Before ImGui's own callbacks, which call these after theirs.
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    Events& e = *events_of(w);
    e.frames_to_draw = 3;
    if (action != GLFW_RELEASE && !ImGui::GetIO().WantTextInput) e.keys.push_back(key);
  });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned c) {
    Events& e = *events_of(w);
    e.frames_to_draw = 3;
    if (!ImGui::GetIO().WantTextInput) e.characters.push_back(c);
  });
  glfwSetCursorPosCallback(
      window, [](GLFWwindow* w, double, double) { events_of(w)->frames_to_draw = 3; });
  glfwSetMouseButtonCallback(
      window, [](GLFWwindow* w, int, int, int) { events_of(w)->frames_to_draw = 3; });
  glfwSetScrollCallback(
      window, [](GLFWwindow* w, double, double) { events_of(w)->frames_to_draw = 3; });
  glfwSetFramebufferSizeCallback(
      window, [](GLFWwindow* w, int, int) { events_of(w)->frames_to_draw = 3; });
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { events_of(w)->frames_to_draw = 3; });
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);  // no tearing on a real display; the loop paces itself too
  const WindowGL gl;
  unsigned texture = 0;
  gl.GenTextures(1, &texture);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the user's folder
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  float ui_scale = float(given.ui_scale);
  set_ui_scale(ui_scale);

  // The state the controls change: the lesson's options (through their bindings), the
  // caption language, --plain and the progress (none: the still's own picture).
  std::optional<double> progress = options.progress;
  bool playing = false, controls = true, show_keys = false, full_screen = false;
  // "Predict, then show": the animation's start without the panel, so that the class
  // guesses what the lesson's matrix will do before it is shown.
  bool predicting = false;
  int windowed[4] = {0, 0, options.width, options.height};
  std::string error;  // a control's refused value, shown while the last picture stays
  bool dirty = true;  // the picture must be drawn again
  Image picture;
  int saved = 0;
  const double fps = options.fps, length = 60 / fps;  // a 60-frame animation at --fps
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_frame = Clock::now();
  std::map<const Binding*, std::string> edits;  // text fields being typed in
  // For bench (HOMOGEN_LIVE_STATS set): how long each picture took while playing, and
  // how many pictures and window frames were drawn in all.
  std::vector<double> playing_ms, frame_ms;  // the picture; the whole window frame
  long pictures = 0, window_frames = 0;

  // Applies `text` to an option; a refusal (its parser, or a check of the options
  // together) puts the option back and is shown.
  const auto apply = [&](Binding& option, const std::string& text) {
    const std::string before = option.current();
    try {
      option.assign(text);
      option.given = text;
      for (const auto& rule : checks_) rule();
      error.clear();
      dirty = true;
    } catch (const std::exception& refused) {
      error = one_line(refused.what());
      try {
        if (option.control != Control::text || !before.empty()) option.assign(before);
      } catch (const std::exception&) {
      }
    }
  };

  // The command that renders the picture shown: every option that differs from its
  // default, shell-quoted.
  const auto command = [&]() {
    std::string line = shell_word(invoked_as_);
    const auto add = [&line](const std::string& word) { line += " " + shell_word(word); };
    if (options.width != 1280 || options.height != 720) {
      add("--size");
      add(std::to_string(options.width) + "x" + std::to_string(options.height));
    }
    if (options.samples_given) add("--samples"), add(std::to_string(options.samples));
    if (options.lang != "en") add("--lang"), add(options.lang);
    if (options.plain) add("--plain");
    if (progress) add("--progress"), add(exact_text(*progress));
    for (Binding* option : lesson_options()) {
      const std::string now = option->current();
      if (now == option->default_text) continue;
      add(option->name);
      if (option->control != Control::flag)
        add(now);
      else if (now.empty())
        add("off");
    }
    return line;
  };

  const auto save = [&]() {
    const fs::path dir = options.out_is_default ? fs::path("out") : out_dir;
    fs::path file;
    do file = dir / (info_.id + "-live-" + std::to_string(++saved) + ".png");
    while (fs::exists(fs::symlink_status(file)));
    OutputPlan plan;
    plan.files.push_back({"s", file});
    if (options.out_is_default) plan.may_create = dir;
    try {
      Outputs outputs(plan);
      outputs.write_png(file, picture);
      outputs.commit();
      std::cout << "saved " << file.string() << "\n  the same picture: " << command()
                << std::endl;
      error.clear();
    } catch (const Error& failed) {
      error = one_line(failed.what());
      std::cerr << info_.id << ": " << error << "\n";
    }
  };

  while (!glfwWindowShouldClose(window)) {
    if (playing) {  // wait for the next frame at --fps at most
      const double wait =
          1 / fps - std::chrono::duration<double>(Clock::now() - last_frame).count();
      if (wait > 0)
        glfwWaitEventsTimeout(wait);
      else
        glfwPollEvents();
    } else if (events.frames_to_draw > 0) {
      glfwPollEvents();
    } else {
      glfwWaitEvents();
    }
    if (glfwWindowShouldClose(window)) break;
    const Clock::time_point frame_start = Clock::now();  // after the wait
    if (playing) {
      const Clock::time_point now = Clock::now();
      const double step = std::chrono::duration<double>(now - last_frame).count() / length;
      if (step >= 1 / (fps * length) * 0.999) {
        progress = std::fmod(progress.value_or(0) + step, 1.0);
        last_frame = now;
        dirty = true;
      }
    }

    // Keys of the window's own.
    const double frame_step = 1.0 / 59;
    for (int key : events.keys) {
      switch (key) {
        case GLFW_KEY_ESCAPE:
        case GLFW_KEY_Q: glfwSetWindowShouldClose(window, 1); break;
        case GLFW_KEY_S:
          if (predicting)  // the hidden panel has no headless command
            error = options.lang == "hu" ? "előbb p: a tipp képe nem menthető"
                                         : "p first: a prediction's picture is not saved";
          else
            save();
          break;
        case GLFW_KEY_P:
          predicting = !predicting;
          playing = false;
          dirty = true;
          break;
        case GLFW_KEY_L:
          options.lang = options.lang == "en" ? "hu" : "en";
          glfwSetWindowTitle(window, (info_.id + " — " + info_.title.in(options.lang)).c_str());
          dirty = true;
          break;
        case GLFW_KEY_H: controls = !controls; break;
        case GLFW_KEY_SPACE:
          playing = !playing;
          last_frame = Clock::now();
          if (playing && !progress) progress = 0.0;
          break;
        case GLFW_KEY_LEFT:
        case GLFW_KEY_RIGHT:
          playing = false;
          progress = std::clamp(
              progress.value_or(1.0) + (key == GLFW_KEY_LEFT ? -1 : 1) * frame_step, 0.0, 1.0);
          dirty = true;
          break;
        case GLFW_KEY_F1: show_keys = !show_keys; break;
        case GLFW_KEY_F: {
          full_screen = !full_screen;
          if (full_screen) {
            glfwGetWindowPos(window, &windowed[0], &windowed[1]);
            glfwGetWindowSize(window, &windowed[2], &windowed[3]);
            GLFWmonitor* monitor = glfwGetPrimaryMonitor();
            const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
            if (mode)
              glfwSetWindowMonitor(window, monitor, 0, 0, mode->width, mode->height,
                                   mode->refreshRate);
          } else {
            glfwSetWindowMonitor(window, nullptr, windowed[0], windowed[1], windowed[2],
                                 windowed[3], 0);
          }
          break;
        }
        case GLFW_KEY_PAGE_DOWN:
        case GLFW_KEY_PAGE_UP: {
          const std::vector<fs::path> lessons = sibling_lessons();
          std::error_code ignored;
          const fs::path self = fs::read_symlink("/proc/self/exe", ignored);
          const auto here = std::find(lessons.begin(), lessons.end(), self);
          if (lessons.empty() || here == lessons.end()) break;
          const size_t n = lessons.size(), at = size_t(here - lessons.begin());
          const fs::path next = lessons[(at + (key == GLFW_KEY_PAGE_DOWN ? 1 : n - 1)) % n];
          int x = 0, y = 0, w = 0, h = 0;
          glfwGetWindowPos(window, &x, &y);
          glfwGetFramebufferSize(window, &w, &h);
          setenv("HOMOGEN_LIVE_POSITION", (std::to_string(x) + "," + std::to_string(y)).c_str(),
                 1);
          std::vector<std::string> words = {
              next.string(), "--live",    "--size", std::to_string(w) + "x" + std::to_string(h),
              "--lang",      options.lang};
          if (options.plain) words.push_back("--plain");
          std::vector<char*> argv;
          for (std::string& word : words) argv.push_back(word.data());
          argv.push_back(nullptr);
          std::cout.flush();
          execv(argv[0], argv.data());
          error = "cannot open " + next.string();
          break;
        }
        default: break;
      }
    }
    for (unsigned c : events.characters) {
      if (c == '?') show_keys = !show_keys;
      if (c == '+' || c == '-') {
        ui_scale = std::clamp(ui_scale + (c == '+' ? 0.25f : -0.25f), 0.75f, 3.0f);
        set_ui_scale(ui_scale);
      }
    }
    events.keys.clear();
    events.characters.clear();

    // The controls, built from the option declarations.
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    if (controls) {
      // Anchored bottom right, over the panel's foot, however its size changes: the title,
      // the formula and the scene stay in sight.
      ImGui::SetNextWindowPos(ImVec2(float(width) - 8 * ui_scale, float(height) - 8 * ui_scale),
                              ImGuiCond_Always, ImVec2(1, 1));
      ImGui::Begin(info_.id.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize);
      const bool hu = options.lang == "hu";
      float shown = float(progress.value_or(1.0));
      if (ImGui::SliderFloat(hu ? "haladás" : "progress", &shown, 0.0f, 1.0f, "%.3f"))
        progress = shown, playing = false, dirty = true;
      ImGui::SameLine();
      if (ImGui::Button(playing ? (hu ? "szünet" : "pause") : (hu ? "lejátszás" : "play"))) {
        playing = !playing;
        last_frame = Clock::now();
        if (playing && !progress) progress = 0.0;
      }
      int language = options.lang == "hu";
      const char* languages[] = {"English", "magyar"};
      if (ImGui::Combo("--lang", &language, languages, 2)) {
        options.lang = language ? "hu" : "en";
        dirty = true;
      }
      if (ImGui::Checkbox("--plain", &options.plain)) dirty = true;
      ImGui::Separator();
      for (Binding* option : lesson_options()) {
        ImGui::PushID(option);
        const std::string now = option->current();
        const char* label = option->name.c_str();
        switch (option->control) {
          case Control::number: {
            double value = std::strtod(now.c_str(), nullptr);
            if (ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &option->range.lo,
                                    &option->range.hi, "%.3g"))
              apply(*option, exact_text(value));
            break;
          }
          case Control::integer: {
            int value = std::atoi(now.c_str());
            const int lo = int(option->range.lo), hi = int(option->range.hi);
            if (ImGui::SliderInt(label, &value, lo, hi)) apply(*option, std::to_string(value));
            break;
          }
          case Control::vector:
          case Control::list: {
            std::vector<double> values;
            for (size_t start = 0; start <= now.size();) {
              const size_t comma = std::min(now.find(',', start), now.size());
              values.push_back(std::strtod(now.substr(start, comma - start).c_str(), nullptr));
              start = comma + 1;
            }
            if (ImGui::DragScalarN(label, ImGuiDataType_Double, values.data(),
                                   int(values.size()), 0.01f, &option->range.lo,
                                   &option->range.hi, "%.3g")) {
              std::string text;
              for (double v : values) text += (text.empty() ? "" : ",") + exact_text(v);
              apply(*option, text);
            }
            break;
          }
          case Control::choice: {
            int chosen = int(std::find(option->choices.begin(), option->choices.end(), now) -
                             option->choices.begin());
            std::vector<const char*> names;
            for (const std::string& c : option->choices) names.push_back(c.c_str());
            if (ImGui::Combo(label, &chosen, names.data(), int(names.size())))
              apply(*option, option->choices[size_t(chosen)]);
            break;
          }
          case Control::flag: {
            bool on = !now.empty();
            if (ImGui::Checkbox(label, &on)) apply(*option, on ? "on" : "off");
            break;
          }
          case Control::text: {
            std::string& typed = edits.try_emplace(option, now).first->second;
            char buffer[512];
            std::snprintf(buffer, sizeof buffer, "%s", typed.c_str());
            if (ImGui::InputText(label, buffer, sizeof buffer)) typed = buffer;
            if (ImGui::IsItemDeactivatedAfterEdit()) apply(*option, typed);
            break;
          }
        }
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("%s %s: %s", option->name.c_str(), option->metavar.c_str(),
                            option->help.c_str());
        ImGui::PopID();
      }
      if (predicting)
        ImGui::TextColored(
            ImVec4(0.85f, 0.45f, 0.05f, 1), "%s",
            hu ? "Mi fog történni? (p: megmutatja)" : "What will happen? (p shows it)");
      if (!error.empty()) ImGui::TextColored(ImVec4(0.75f, 0.1f, 0.1f, 1), "%s", error.c_str());
      ImGui::TextDisabled(hu ? "? billentyűk   s mentés   h elrejtés"
                             : "? keys   s save   h hide");
      ImGui::End();
    }
    if (show_keys) {
      ImGui::SetNextWindowPos(ImVec2(float(width) * 0.5f, float(height) * 0.5f),
                              ImGuiCond_Always, ImVec2(0.5f, 0.5f));
      ImGui::Begin(options.lang == "hu" ? "billentyűk###keys" : "keys###keys", &show_keys,
                   ImGuiWindowFlags_AlwaysAutoResize);
      ImGui::TextUnformatted(options.lang == "hu" ? keys_help_hu : keys_help);
      ImGui::End();
    }

    // The picture, drawn again only when something changed it.
    const glm::ivec2 drawn_in = {std::max(width, 16), std::max(height, 16)};
    const glm::ivec2 size = options.plain ? drawn_in : captions_size(drawn_in.x, drawn_in.y);
    if (width > 0 && height > 0 &&
        (dirty || size.x != picture.width || size.y != picture.height)) {
      context.make_current();
      options.width = size.x, options.height = size.y;
      options.progress = predicting ? std::optional<double>(0.0) : progress;
      try {
        if (!target || target->width() != size.x || target->height() != size.y)
          target.emplace(size.x, size.y, samples);
        const Clock::time_point start = Clock::now();
        picture = draw_picture(info_, options, 0, options.progress.has_value(), renderer,
                               *target, draw, !predicting)
                      .image;
        ++pictures;
        if (playing)
          playing_ms.push_back(
              std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      } catch (const std::exception& failed) {
        error = one_line(failed.what());
      }
      glfwMakeContextCurrent(window);
      gl.BindTexture(gl_texture_2d, texture);
      const unsigned filter = size.x == width && size.y == height ? gl_nearest : gl_linear;
      gl.TexParameteri(gl_texture_2d, gl_min_filter, int(filter));
      gl.TexParameteri(gl_texture_2d, gl_mag_filter, int(filter));
      gl.PixelStorei(gl_unpack_alignment, 1);
      gl.TexImage2D(gl_texture_2d, 0, int(gl_rgb), picture.width, picture.height, 0, gl_rgb,
                    gl_unsigned_byte, picture.pixels.data());
      dirty = false;
      events.frames_to_draw = std::max(events.frames_to_draw, 1);
    }
    // The picture fills the window (scaled down only below the captions' sizes).
    ImGui::GetBackgroundDrawList()->AddImage(
        reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture)), ImVec2(0, 0),
        ImVec2(float(width) / ImGui::GetIO().DisplayFramebufferScale.x,
               float(height) / ImGui::GetIO().DisplayFramebufferScale.y));
    ImGui::Render();
    if (events.frames_to_draw > 0 || playing) {
      gl.Viewport(0, 0, width, height);
      gl.ClearColor(0.2f, 0.2f, 0.2f, 1);
      gl.Clear(gl_color_buffer_bit);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      glfwSwapBuffers(window);
      ++window_frames;
      if (playing)
        frame_ms.push_back(
            std::chrono::duration<double, std::milli>(Clock::now() - frame_start).count());
      --events.frames_to_draw;
    }
  }
  if (std::getenv("HOMOGEN_LIVE_STATS")) {
    const auto at = [](std::vector<double> ms, double share) {
      std::sort(ms.begin(), ms.end());
      return ms.empty() ? 0.0 : ms[size_t(share * double(ms.size() - 1))];
    };
    std::fprintf(
        stderr,
        "live: %ld pictures, %ld window frames; playing, %zu pictures: median %.1f ms, "
        "95th percentile %.1f ms; %zu window frames: median %.1f ms, 95th percentile "
        "%.1f ms\n",
        pictures, window_frames, playing_ms.size(), at(playing_ms, 0.5), at(playing_ms, 0.95),
        frame_ms.size(), at(frame_ms, 0.5), at(frame_ms, 0.95));
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  return 0;
}

}  // namespace hg
