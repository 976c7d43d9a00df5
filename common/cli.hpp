// The command line every lesson speaks (docs/LESSON_CONTRACT.md), on OIIO::ArgParse.
//
// Values are parsed strictly: "1,5", "12abc", "nan", "inf" and out-of-range values are
// UsageErrors that name the option, so a typo never turns into a silent default.
#pragma once

#include "backend.hpp"

#include <glm/glm.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hg {

// The closed interval a number must lie in.
struct Range {
  double lo, hi;
};

// Strict parsers (exposed for the tests). `option` names the value in the error.
double parse_number(std::string_view text, std::string_view option, Range range);
int parse_int(std::string_view text, std::string_view option, Range range);
glm::dvec3 parse_vec3(std::string_view text, std::string_view option, Range range);
std::vector<double> parse_list(std::string_view text, std::string_view option, size_t count,
                               Range range);
glm::ivec2 parse_size(std::string_view text, std::string_view option);  // "WxH"
std::string parse_choice(std::string_view text, std::string_view option,
                         const std::vector<std::string>& choices);
// --anim: "gif", "mp4", "gif,mp4" (in the order given) or "none" (an empty list).
std::vector<std::string> parse_animations(std::string_view text);

enum class DiagnoseFormat { text, json };  // --diagnose, --diagnose=json

// The options every lesson has.
struct CommonOptions {
  std::filesystem::path out;       // still image; animations write STEM/ and STEM.gif
  bool out_is_default = false;     // out/NN_name.png: out/ may be created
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
};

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

 private:
  struct Binding {
    std::string declaration;  // "--t X,Y,Z" as ArgParse reads it; a flag has no metavar
    std::string help;
    std::function<void(std::string_view)> assign;  // parses and stores, or throws
    std::optional<std::string> given;              // the text after the option, if given
    int times = 0;                                 // how often it was given
  };
  void add(const char* name, const char* metavar, std::string help,
           std::function<void(std::string_view)> assign, bool is_flag = false);

  std::string program_, summary_;
  std::vector<std::unique_ptr<Binding>> bindings_;
};

}  // namespace hg
