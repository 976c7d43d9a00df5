// The command line every lesson speaks (docs/LESSON_CONTRACT.md).
//
// Values are parsed strictly: "1,5", "12abc", "nan", "inf" and out-of-range values are
// UsageErrors that name the option, so a typo never turns into a silent default.
#pragma once

#include "base/text.hpp"
#include "gl/backend.hpp"
#include "gl/diagnose.hpp"      // DiagnoseFormat
#include "math/quaternion.hpp"  // slide::Quat: AxisAngle::quat

#include <glm/glm.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hg {

// The closed interval a number must lie in, less the numbers nearer 0 than `least` when
// that is above 0: {-3, 3, 0.05} is [-3, -0.05] ∪ [0.05, 3] (a scale factor that must not
// flatten). --help prints the same rule that the parser checks.
struct Range {
  double lo, hi;
  double least = 0;  // |x| ≥ least as well; 0: no gap
};

// The shortest vector that has a direction here: its largest |component| must be at least
// the smallest normal double (2.2e-308), below which a number loses digits as it is read,
// so the direction would not be the one typed. 0,0,0 has none.
inline constexpr double shortest_direction = 2.2250738585072014e-308;  // DBL_MIN

// A value as the user typed it, in quotes, control characters escaped ("en\nhu"), so
// that an error quoting it stays one line.
std::string in_quotes(std::string_view text);

// Strict parsers (exposed for the tests). `option` names the value in the error.
double parse_number(std::string_view text, std::string_view option, Range range);
int parse_int(std::string_view text, std::string_view option, Range range);
glm::dvec3 parse_vec3(std::string_view text, std::string_view option, Range range);
// A direction X,Y,Z: parse_vec3, then require_direction.
glm::dvec3 parse_direction(std::string_view text, std::string_view option, Range range);
// Throws a UsageError "OPTION: TYPED has no direction (...)" unless v has a direction (see
// shortest_direction); `typed` says what was typed, quoted: "\"0,0,0\"", or "the axis of
// \"0,0,0,30\"" for a vector inside a longer value.
void require_direction(const glm::dvec3& v, std::string_view option, const std::string& typed);
// The rule require_direction checks, for --help: "not 0,0,0: the largest |X|, |Y|, |Z| ...".
std::string direction_rule();
std::vector<double> parse_list(std::string_view text, std::string_view option, size_t count,
                               Range range);
// A rotation as typed, X,Y,Z,DEG: DEG degrees about the axis X,Y,Z, which must have a
// direction (require_direction); the lesson makes it a quaternion or a matrix.
struct AxisAngle {
  glm::dvec3 axis;
  double degrees;
  slide::Quat quat() const;  // its unit quaternion q̂ = (sin(θ/2) u, cos(θ/2))
};
AxisAngle parse_axis_angle(std::string_view text, std::string_view option, Range range);
// Rotations X,Y,Z,DEG/X,Y,Z,DEG/..., at least `at_least` of them.
std::vector<AxisAngle> parse_axis_angles(std::string_view text, std::string_view option,
                                         Range range, size_t at_least);
glm::ivec2 parse_size(std::string_view text, std::string_view option);  // "WxH"
std::string parse_choice(std::string_view text, std::string_view option,
                         const std::vector<std::string>& choices);
// --anim: "gif", "mp4", "gif,mp4" (in the order given) or "none" (an empty list).
std::vector<std::string> parse_animations(std::string_view text);

// The options every lesson has.
struct CommonOptions {
  std::filesystem::path out;       // still image; animations write STEM/ and STEM.gif
  bool out_is_default = false;     // out/NN_name.png: out/ may be created
  bool picture = true;             // false: --out none, only the --json
  int width = 1280, height = 720;  // pixels
  int samples = 4;                 // MSAA samples, 0 = off
  bool samples_given = false;      // an explicit --samples is never clamped
  Backend backend = Backend::automatic;
  std::optional<int> device;                      // EGL device index
  int frames = 1;                                 // >= 2: an animation
  double fps = 30;                                // animation frame rate
  std::vector<std::string> animations = {"gif"};  // --anim: STEM.gif, STEM.mp4 (none: {})
  std::optional<std::filesystem::path> json;
  bool plain = false;       // only the lesson's objects, no grid/axes/captions
  std::string lang = "en";  // caption language: en or hu
  bool help = false;        // --help was given: usage is printed, nothing rendered
  bool about = false;       // --about: the lesson's one line is printed, nothing rendered
  bool about_json = false;  // --about=json: the same as one JSON object
  std::optional<DiagnoseFormat> diagnose;  // --diagnose[=json]: probe GL, render nothing
  std::optional<double> progress;          // --progress P: the still at P of the animation
  bool live = false;                       // --live: the lesson in a window (live.cpp)
  double ui_scale = 1.25;                  // --ui-scale: its controls' size
  std::optional<std::filesystem::path>
      live_script;  // --live-script: timed input (live_script.hpp)
};

// What a live window shows for an option (live.hpp): a slider for a number in its range,
// three fields for a vector, a list for a choice, a box for a flag, a text field read by
// the option's own parser for the rest.
enum class Control { number, integer, vector, list, choice, flag, text };

// A value as the command line would take it back: the shortest text that reads as the
// same double ("0.1", "1e-09").
std::string exact_text(double x);

// A live control's label, read from its option's help: the first clause (up to ":", ";",
// " (" or a ", " that ends it; "s_x, s_y, s_z" is one list), without a leading "the ", at
// most 36 letters (cut at a word, "…"): "--phi", "rotation angle φ, counter-clockwise
// ..." is "rotation angle φ". A choice whose help describes its values ("ortho,
// perspective, ...") is named by the option: "mode".
std::string control_label(std::string_view name, std::string_view help,
                          const std::vector<std::string>& choices = {});

class CommandLine {
 public:
  CommandLine(std::string program, std::string summary);

  // A lesson option bound to a variable that already holds its default. The text after
  // the metavar in `help` is printed with the default and the range.
  void option(const char* name, const char* metavar, const char* help, double& value,
              Range range);
  void option(const char* name, const char* metavar, const char* help, int& value, Range range);
  void option(const char* name, const char* metavar, const char* help, glm::dvec3& value,
              Range range);
  void option(const char* name, const char* metavar, const char* help,
              std::vector<double>& value, Range range);  // fixed count = value.size()
  void option(const char* name, const char* metavar, const char* help,
              std::optional<std::vector<double>>& value, size_t count,
              Range range);  // default none
  // A direction X,Y,Z (parse_direction): any length but too short (shortest_direction),
  // which --help states; the lesson normalises it (slide::unit).
  void direction(const char* name, const char* help, glm::dvec3& value, Range range);
  void direction(const char* name, const char* help, std::optional<glm::dvec3>& value,
                 Range range);  // default none
  // A rotation X,Y,Z,DEG (parse_axis_angle), each number in `range`; and a list of them,
  // "/" between, default none (parse_axis_angles).
  void rotation(const char* name, const char* help, AxisAngle& value, Range range);
  void rotations(const char* name, const char* help,
                 std::optional<std::vector<AxisAngle>>& value, Range range, size_t at_least);
  void option(const char* name, const char* help, std::string& value,
              std::vector<std::string> choices);
  void flag(const char* name, const char* help, bool& value);
  // An option with its own syntax: `parse` reads the text and stores what it means, or
  // throws UsageError naming the option (e.g. a list of keys "x,y,z,DEG/x,y,z,DEG/...").
  void option(const char* name, const char* metavar, const char* help,
              std::function<void(std::string_view)> parse);

  // Parses argv: UsageError on any bad option or value. --help prints the usage whatever
  // else is given; --about and --diagnose each stand alone: they render nothing, so no
  // other option would mean anything.
  CommonOptions parse(int argc, const char* const* argv);

  // After parse: the text given after option `name` as typed, or nullopt if it was not
  // given (for a check() that quotes it).
  std::optional<std::string> given(std::string_view name) const;

  struct Binding {
    std::string name;     // "--t"
    std::string metavar;  // "X,Y,Z"; a flag has none
    std::string help;
    Text label;  // a live control's: "rotation angle φ", "elforgatási szög φ" (control_label)
    std::function<void(std::string_view)> assign;  // parses and stores, or throws
    std::optional<std::string> given;              // the text after the option, if given
    int times = 0;                                 // how often it was given
    bool is_flag() const { return metavar.empty(); }
    // For a live window's controls: the kind, the range or choices, and the value now as
    // the command line would give it ("" for a flag that is off, or a text option at its
    // default); its text before any was given.
    Control control = Control::text;
    Range range = {0, 0};
    std::vector<std::string> choices;
    std::function<std::string()> current;
    std::string default_text;
  };
  // The lesson's own options, in the order declared (after parse).
  std::vector<Binding*> lesson_options() const;

 private:
  Binding* find(std::string_view name) const;
  const Binding* nearest(std::string_view typed) const;  // a likely typo's option, or none
  void print_help() const;
  Binding& add(const char* name, const char* metavar, std::string help,
               std::function<void(std::string_view)> assign, bool is_flag = false);
  // Sets a binding's control and what reads its value now (and its default, from that).
  static void controlled(Binding& binding, Control control, Range range,
                         std::function<std::string()> current);
  size_t lesson_count_ = 0;  // the first bindings after parse are the lesson's

  std::string program_, summary_;
  std::vector<std::unique_ptr<Binding>> bindings_;
};

}  // namespace hg
