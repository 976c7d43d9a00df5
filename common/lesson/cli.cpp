// cli.cpp: the command line every lesson speaks: the common options and a lesson's own.
#include "lesson/cli.hpp"

#include "base/error.hpp"
#include "base/split.hpp"
#include "draw/layout.hpp"  // hg::captions_refused: the sizes captions can be laid out at
#include "lesson/control_words.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace hg {

namespace {

// A file name given to --out or --json: not empty, and not an option swallowed as its
// value ("--json --plain").
std::string parse_path(std::string_view text, std::string_view option) {
  if (text.empty()) throw UsageError(std::string(option) + ": the file name is empty");
  if (text[0] == '-')
    throw UsageError(std::string(option) + ": " + in_quotes(text) +
                     " looks like an option, not a file (write " +
                     in_quotes("./" + std::string(text)) + " for a file of that name)");
  return std::string(text);
}

std::string number_text(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

std::string range_text(Range range) {
  if (range.least > 0)
    return "[" + number_text(range.lo) + ", " + number_text(-range.least) + "] ∪ [" +
           number_text(range.least) + ", " + number_text(range.hi) + "]";
  return "[" + number_text(range.lo) + ", " + number_text(range.hi) + "]";
}

bool inside(double value, Range range) {
  return value >= range.lo && value <= range.hi && std::abs(value) >= range.least;
}

}  // namespace

std::string in_quotes(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(c));
      out += escaped;
    }
  }
  return out + "\"";
}

double parse_number(std::string_view text, std::string_view option, Range range) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (!text.empty() && error == std::errc::result_out_of_range &&
      end == text.data() + text.size())
    throw UsageError(std::string(option) + ": " + in_quotes(text) +
                     " is out of the range of a double");
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw UsageError(std::string(option) + ": " + in_quotes(text) + " is not a number");
  if (!std::isfinite(value))
    throw UsageError(std::string(option) + ": " + in_quotes(text) + " is not a finite number");
  if (!inside(value, range))
    throw UsageError(std::string(option) + ": " + in_quotes(text) + " is outside " +
                     range_text(range));
  return value;
}

int parse_int(std::string_view text, std::string_view option, Range range) {
  long long value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  const bool whole = !text.empty() && end == text.data() + text.size();
  const bool too_long = whole && error == std::errc::result_out_of_range;  // outside any range
  if (!too_long && (!whole || error != std::errc()))
    throw UsageError(std::string(option) + ": " + in_quotes(text) + " is not a whole number");
  if (too_long || !inside(double(value), range))
    throw UsageError(std::string(option) + ": " + in_quotes(text) + " is outside " +
                     range_text(range));
  return int(value);
}

std::vector<double> parse_list(std::string_view text, std::string_view option, size_t count,
                               Range range) {
  const auto parts = split(text, ',');
  if (parts.size() != count)
    throw UsageError(std::string(option) + ": " + in_quotes(text) + " needs " +
                     std::to_string(count) + " comma-separated numbers");
  std::vector<double> values;
  for (std::string_view part : parts) values.push_back(parse_number(part, option, range));
  return values;
}

glm::dvec3 parse_vec3(std::string_view text, std::string_view option, Range range) {
  const auto v = parse_list(text, option, 3, range);
  return {v[0], v[1], v[2]};
}

void require_direction(const glm::dvec3& v, std::string_view option, const std::string& typed) {
  const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (largest >= shortest_direction) return;
  throw UsageError(std::string(option) + ": " + typed +
                   (largest == 0 ? " has no direction" : " is too short to give a direction") +
                   " (its largest component must be at least " +
                   number_text(shortest_direction) + " in size" +
                   (largest == 0 ? ")" : ": smaller numbers lose digits as they are read)"));
}

glm::dvec3 parse_direction(std::string_view text, std::string_view option, Range range) {
  const glm::dvec3 v = parse_vec3(text, option, range);
  require_direction(v, option, in_quotes(text));
  return v;
}

slide::Quat AxisAngle::quat() const {
  return slide::quat_from_axis_angle(axis, glm::radians(degrees));
}

AxisAngle parse_axis_angle(std::string_view text, std::string_view option, Range range) {
  const std::vector<double> v = parse_list(text, option, 4, range);
  const AxisAngle rotation{{v[0], v[1], v[2]}, v[3]};
  require_direction(rotation.axis, option, "the axis of " + in_quotes(text));
  return rotation;
}

std::vector<AxisAngle> parse_axis_angles(std::string_view text, std::string_view option,
                                         Range range, size_t at_least) {
  std::vector<AxisAngle> rotations;
  for (std::string_view typed : split(text, '/'))
    rotations.push_back(parse_axis_angle(typed, option, range));
  if (rotations.size() < at_least)
    throw UsageError(std::string(option) + ": " + in_quotes(text) + " needs " +
                     std::to_string(at_least) + " or more rotations");
  return rotations;
}

glm::ivec2 parse_size(std::string_view text, std::string_view option) {
  const size_t x = text.find('x');
  if (x == std::string_view::npos)
    throw UsageError(std::string(option) + ": " + in_quotes(text) + " is not WIDTHxHEIGHT");
  const Range pixels{16, 16384};  // llvmpipe's largest surface is 16384^2
  return {parse_int(text.substr(0, x), option, pixels),
          parse_int(text.substr(x + 1), option, pixels)};
}

std::vector<std::string> parse_animations(std::string_view text) {
  if (text == "none") return {};
  std::vector<std::string> formats;
  for (size_t start = 0;;) {
    const size_t comma = std::min(text.find(',', start), text.size());
    std::string format =
        parse_choice(text.substr(start, comma - start), "--anim", {"gif", "mp4", "none"});
    if (format == "none") throw UsageError("--anim: none stands alone");
    if (std::find(formats.begin(), formats.end(), format) != formats.end())
      throw UsageError("--anim: " + format + " is given twice");
    formats.push_back(std::move(format));
    if (comma == text.size()) return formats;
    start = comma + 1;
  }
}

std::string parse_choice(std::string_view text, std::string_view option,
                         const std::vector<std::string>& choices) {
  std::string list;
  for (const std::string& choice : choices) {
    if (choice == text) return choice;
    list += (list.empty() ? "" : "|") + choice;
  }
  throw UsageError(std::string(option) + ": " + in_quotes(text) + " is not one of " + list);
}

CommandLine::CommandLine(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {}

std::string exact_text(double x) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, x).ptr;
  return std::string(text, end);
}

std::string control_label(std::string_view name, std::string_view help,
                          const std::vector<std::string>& choices) {
  std::string_view text = help;
  // A one-word heading ("stereo: eye separation") stays with what it heads.
  const size_t colon = text.find(": ");
  const bool heading = colon != std::string_view::npos &&
                       text.substr(0, colon).find(' ') == std::string_view::npos;
  size_t end = text.size();
  for (std::string_view stop : {"; ", " ("}) end = std::min(end, text.find(stop));
  if (!heading) end = std::min(end, colon);
  // ", " ends the clause unless a symbol of a list follows it ("s_x, s_y, s_z", "T, R, S").
  for (size_t comma = text.find(", "); comma < end; comma = text.find(", ", comma + 2)) {
    const std::string_view next = text.substr(comma + 2);
    if (next.substr(0, next.find_first_of(" ,")).size() > 3) end = comma;
  }
  text = text.substr(0, end);
  if (text.rfind("the ", 0) == 0) text.remove_prefix(4);
  const std::string_view first = text.substr(0, text.find_first_of(" ,"));
  if (text.empty() || std::find(choices.begin(), choices.end(), first) != choices.end())
    return std::string(name.substr(std::min(name.find_first_not_of('-'), name.size())));
  // At most 36 letters (UTF-8: a letter is a byte that does not continue one).
  constexpr size_t most = 36;
  size_t letters = 0, cut = text.size(), space = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;
    if (text[i] == ' ') space = i;
    if (++letters > most) {
      cut = space;
      break;
    }
  }
  return cut == text.size() ? std::string(text) : std::string(text.substr(0, cut)) + "…";
}

namespace {

// Numbers as the command line takes a list of them, comma-separated, each as `format`
// writes it: exact_text (what reads back as the same double) or number_text (for --help).
std::string list_text(const double* x, size_t count, std::string (*format)(double)) {
  std::string text;
  for (size_t i = 0; i < count; ++i) text += (i ? "," : "") + format(x[i]);
  return text;
}
std::string exact_list(const double* x, size_t count) {
  return list_text(x, count, exact_text);
}

}  // namespace

CommandLine::Binding& CommandLine::add(const char* name, const char* metavar, std::string help,
                                       std::function<void(std::string_view)> assign,
                                       bool is_flag) {
  Binding& binding = *bindings_.emplace_back(std::make_unique<Binding>());
  binding.name = name;
  binding.metavar = is_flag ? "" : metavar;
  binding.label = in_both(control_label(name, help));
  binding.help = std::move(help);
  binding.assign = std::move(assign);
  // A text option keeps what was given last: its parser's variable is the lesson's own.
  binding.current = [&binding] { return binding.given.value_or(""); };
  return binding;
}

void CommandLine::controlled(Binding& binding, Control control, Range range,
                             std::function<std::string()> current) {
  binding.control = control;
  binding.range = range;
  binding.current = std::move(current);
  binding.default_text = binding.current();
}

void CommandLine::option(const char* name, const char* metavar, const char* help, double& value,
                         Range range) {
  controlled(add(name, metavar,
                 std::string(help) + " (default " + number_text(value) + ", range " +
                     range_text(range) + ")",
                 [&value, name, range](std::string_view text) {
                   value = parse_number(text, name, range);
                 }),
             Control::number, range, [&value] { return exact_text(value); });
}

void CommandLine::option(const char* name, const char* metavar, const char* help, int& value,
                         Range range) {
  controlled(add(name, metavar,
                 std::string(help) + " (default " + std::to_string(value) + ", range " +
                     range_text(range) + ")",
                 [&value, name, range](std::string_view text) {
                   value = parse_int(text, name, range);
                 }),
             Control::integer, range, [&value] { return std::to_string(value); });
}

void CommandLine::option(const char* name, const char* metavar, const char* help,
                         glm::dvec3& value, Range range) {
  controlled(add(name, metavar,
                 std::string(help) + " (default " + list_text(&value.x, 3, number_text) +
                     ", each in " + range_text(range) + ")",
                 [&value, name, range](std::string_view text) {
                   value = parse_vec3(text, name, range);
                 }),
             Control::vector, range, [&value] { return exact_list(&value.x, 3); });
}

void CommandLine::option(const char* name, const char* metavar, const char* help,
                         std::vector<double>& value, Range range) {
  const std::string defaults = list_text(value.data(), value.size(), number_text);
  controlled(
      add(name, metavar,
          std::string(help) + " (default " + defaults + ", each in " + range_text(range) + ")",
          [&value, name, range](std::string_view text) {
            value = parse_list(text, name, value.size(), range);
          }),
      Control::list, range, [&value] { return exact_list(value.data(), value.size()); });
}

void CommandLine::option(const char* name, const char* metavar, const char* help,
                         std::optional<std::vector<double>>& value, size_t count, Range range) {
  add(name, metavar, std::string(help) + " (default none, each in " + range_text(range) + ")",
      [&value, name, count, range](std::string_view text) {
        value = parse_list(text, name, count, range);
      });
}

std::string direction_rule() {
  return "not 0,0,0: the largest |X|, |Y|, |Z| at least " + number_text(shortest_direction);
}

void CommandLine::direction(const char* name, const char* help, glm::dvec3& value,
                            Range range) {
  controlled(add(name, "X,Y,Z",
                 std::string(help) + " (default " + list_text(&value.x, 3, number_text) +
                     ", each in " + range_text(range) + "; " + direction_rule() + ")",
                 [&value, name, range](std::string_view text) {
                   value = parse_direction(text, name, range);
                 }),
             Control::vector, range, [&value] { return exact_list(&value.x, 3); });
}

void CommandLine::direction(const char* name, const char* help,
                            std::optional<glm::dvec3>& value, Range range) {
  add(name, "X,Y,Z",
      std::string(help) + " (default none, each in " + range_text(range) + "; " +
          direction_rule() + ")",
      [&value, name, range](std::string_view text) {
        value = parse_direction(text, name, range);
      });
}

void CommandLine::rotation(const char* name, const char* help, AxisAngle& value, Range range) {
  auto text = [&value](std::string (*format)(double)) {  // X,Y,Z,DEG as it is now
    const double numbers[] = {value.axis.x, value.axis.y, value.axis.z, value.degrees};
    return list_text(numbers, 4, format);
  };
  controlled(add(name, "X,Y,Z,DEG",
                 std::string(help) + " (default " + text(number_text) + ", each in " +
                     range_text(range) + "; the axis " + direction_rule() + ")",
                 [&value, name, range](std::string_view typed) {
                   value = parse_axis_angle(typed, name, range);
                 }),
             Control::list, range, [text] { return text(exact_text); });
}

void CommandLine::rotations(const char* name, const char* help,
                            std::optional<std::vector<AxisAngle>>& value, Range range,
                            size_t at_least) {
  add(name, "X,Y,Z,DEG/X,Y,Z,DEG/...",
      std::string(help) + " (default none; " + std::to_string(at_least) +
          " or more, each number in " + range_text(range) + ", each axis " + direction_rule() +
          ")",
      [&value, name, range, at_least](std::string_view typed) {
        value = parse_axis_angles(typed, name, range, at_least);
      });
}

void CommandLine::option(const char* name, const char* help, std::string& value,
                         std::vector<std::string> choices) {
  std::string metavar;
  for (const std::string& choice : choices) metavar += (metavar.empty() ? "" : "|") + choice;
  Binding& binding = add(name, metavar.c_str(), std::string(help) + " (default " + value + ")",
                         [&value, name, choices](std::string_view text) {
                           value = parse_choice(text, name, choices);
                         });
  binding.choices = choices;
  binding.label = in_both(control_label(name, help, choices));
  controlled(binding, Control::choice, {0, 0}, [&value] { return value; });
}

void CommandLine::option(const char* name, const char* metavar, const char* help,
                         std::function<void(std::string_view)> parse) {
  add(name, metavar, help, std::move(parse));
}

void CommandLine::flag(const char* name, const char* help, bool& value) {
  controlled(
      add(
          name, "", help, [&value](std::string_view text) { value = text != "off"; }, true),
      Control::flag, {0, 0}, [&value] { return value ? "on" : ""; });
}

std::vector<CommandLine::Binding*> CommandLine::lesson_options() const {
  std::vector<Binding*> options;
  for (size_t i = bindings_.size() - lesson_count_; i < bindings_.size(); ++i)
    options.push_back(bindings_[i].get());
  return options;
}

CommandLine::Binding* CommandLine::find(std::string_view name) const {
  for (const auto& binding : bindings_)
    if (binding->name == name) return binding.get();
  return nullptr;
}

const CommandLine::Binding* CommandLine::nearest(std::string_view typed) const {
  // Levenshtein distance: a name one or two edits from what was typed is a likely typo.
  const auto distance = [](std::string_view a, std::string_view b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      size_t diagonal = row[0];
      row[0] = i;
      for (size_t j = 1; j <= b.size(); ++j) {
        const size_t above = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
        diagonal = above;
      }
    }
    return row[b.size()];
  };
  const Binding* best = nullptr;
  size_t best_distance = 3;
  for (const auto& binding : bindings_)
    if (const size_t d = distance(typed, binding->name); d < best_distance)
      best = binding.get(), best_distance = d;
  return best;
}

// The summary, the usage, then each option with its help beside it, wrapped at 100
// columns.
void CommandLine::print_help() const {
  constexpr size_t indent = 4, columns = 100;
  size_t widest = 0;
  for (const auto& binding : bindings_)
    widest = std::max(widest, binding->name.size() + 1 + binding->metavar.size());
  const size_t column = indent + std::min<size_t>(widest, 24) + 2;
  std::string text = program_ + " -- " + summary_ + "\nUsage: " + program_ + " [options]\n";
  for (const auto& binding : bindings_) {
    std::string line(indent, ' ');
    line += binding->name + (binding->is_flag() ? "" : " " + binding->metavar);
    if (line.size() + 2 > column) {  // too wide: the help starts on the next line
      text += line + "\n";
      line.clear();
    }
    // Words, a range "[a, b]" or "[a, b] ∪ [c, d]" kept whole as one.
    std::vector<std::string> words;
    std::istringstream text_words(binding->help);
    int depth = 0;
    const std::string_view cup = "∪";
    for (std::string word; text_words >> word;) {
      const bool joined =
          !words.empty() && words.back().size() >= cup.size() &&
          words.back().compare(words.back().size() - cup.size(), cup.size(), cup) == 0;
      if (depth > 0 || word == cup || joined)
        words.back() += " " + word;
      else
        words.push_back(word);
      depth += int(std::count(word.begin(), word.end(), '[')) -
               int(std::count(word.begin(), word.end(), ']'));
    }
    bool first = true;
    for (const std::string& word : words) {
      if (!first && line.size() + 1 + word.size() > columns) {
        text += line + "\n";
        line.clear();
        first = true;
      }
      if (first)
        line.resize(column, ' ');
      else
        line += ' ';
      line += word;
      first = false;
    }
    text += line + "\n";
  }
  std::fwrite(text.data(), 1, text.size(), stdout);
}

CommonOptions CommandLine::parse(int argc, const char* const* argv) {
  CommonOptions common;
  std::string size = "1280x720", backend = "auto", out, json;
  int device = -1;
  // The common options, declared like a lesson's own, then the lesson's after them.
  std::vector<std::unique_ptr<Binding>> lesson_bindings = std::move(bindings_);
  lesson_count_ = lesson_bindings.size();
  bindings_.clear();
  add("--out", "FILE.png",
      "the still image; animations write STEM/frame_NNNN.png and the --anim files "
      "beside it (default out/" +
          program_ +
          ".png; out/ is made if missing, any other "
          "directory must exist); none: no picture, only the numbers of --json",
      [&out](std::string_view text) { out = parse_path(text, "--out"); });
  add("--size", "WxH",
      "image size in pixels (default 1280x720, each in [16, 16384]); captions need at "
      "least " +
          captions_smallest() +
          " (the panel then goes below the picture): smaller sizes only with --plain",
      [&size](std::string_view text) { size = text; });
  add("--samples", "N",
      "MSAA samples, 0 = off (default 4, or GL_MAX_SAMPLES if lower; an "
      "explicit N above GL_MAX_SAMPLES is an error)",
      [&common](std::string_view text) {
        common.samples = parse_int(text, "--samples", {0, 64});
        common.samples_given = true;
      });
  add("--backend", "auto|egl|egl-device|egl-surfaceless|osmesa",
      "GL context backend; auto tries EGL device, EGL surfaceless, then OSMesa (default auto)",
      [&backend](std::string_view text) {
        backend = parse_choice(text, "--backend",
                               {"auto", "egl", "egl-device", "egl-surfaceless", "osmesa"});
      });
  add("--device", "N", "EGL device index (default: the first that initialises)",
      [&device](std::string_view text) {
        device = parse_int(text, "--device", {0, 15});
      });
  add("--frames", "N",
      "1 = a still; N >= 2 = an animation, frame k at progress k/(N-1) "
      "(default 1, range [1, 600])",
      [&common](std::string_view text) {
        common.frames = parse_int(text, "--frames", {1, 600});
      });
  add("--fps", "F", "animation frame rate, with --frames (default 30, range [1, 100])",
      [&common](std::string_view text) {
        common.fps = parse_number(text, "--fps", {1, 100});
      });
  const Binding& fps = *bindings_.back();
  add("--anim", "LIST",
      "what an animation writes besides its frames, with --frames: gif, mp4, gif,mp4 or "
      "none (default gif)",
      [&common](std::string_view text) { common.animations = parse_animations(text); });
  const Binding& anim = *bindings_.back();
  add("--json", "FILE", "write the numbers behind every frame as JSON",
      [&json](std::string_view text) { json = parse_path(text, "--json"); });
  add(
      "--plain", "", "only the lesson's objects: no grid, axes, captions or panel",
      [&common](std::string_view) { common.plain = true; }, true);
  add("--lang", "en|hu", "caption language (default en)", [&common](std::string_view text) {
    common.lang = parse_choice(text, "--lang", {"en", "hu"});
  });
  add("--progress", "P",
      "a still at point P of the animation, 0 its start and 1 its end, as its frame would be "
      "drawn (default: the still, the animation's end; range [0, 1])",
      [&common](std::string_view text) {
        common.progress = parse_number(text, "--progress", {0, 1});
      });
  const Binding& progress = *bindings_.back();
  add(
      "--live", "",
      "the lesson in a window, its options as controls (needs a display); s saves the "
      "picture and prints the command that renders it; ? lists the keys",
      [&common](std::string_view) { common.live = true; }, true);
  const Binding& live = *bindings_.back();
  add("--ui-scale", "S",
      "with --live: the size of the controls' text and widgets, 1 = 15-pixel text (default "
      "1.25, range [0.75, 3]; + and - change it in the window)",
      [&common](std::string_view text) {
        common.ui_scale = parse_number(text, "--ui-scale", {0.75, 3});
      });
  const Binding& ui_scale = *bindings_.back();
  add("--live-script", "FILE",
      "with --live: input events read from FILE, each at a window frame (\"FRAME key NAME\", "
      "\"FRAME set OPTION VALUE\"; README, Live in class), for a run that is the same every "
      "time",
      [&common](std::string_view text) {
        common.live_script = parse_path(text, "--live-script");
      });
  const Binding& live_script = *bindings_.back();
  add(
      "--help", "",
      "print this help and exit, whatever else is given: nothing is rendered or written",
      [&common](std::string_view) { common.help = true; }, true);
  const Binding& help = *bindings_.back();
  add(
      "--about", "",
      "print one line: the lesson, its slide section and what it shows (--about=json: its "
      "id, titles, formula and summary as JSON); then exit; takes no other option",
      [&common](std::string_view) { common.about = true; }, true);
  const Binding& about = *bindings_.back();
  add(
      "--diagnose", "",
      "print which GL backend works here and why the others fail (--diagnose=json: as "
      "JSON), then exit: 0 if one works, 5 if none; nothing is rendered or written; takes "
      "no other option",
      [&common](std::string_view) {
        if (!common.diagnose) common.diagnose = DiagnoseFormat::text;
      },
      true);
  const Binding& diagnose = *bindings_.back();
  for (auto& binding : lesson_bindings) bindings_.push_back(std::move(binding));

  // --help answers whatever else is given, even an option that would fail to parse.
  for (int i = 1; i < argc; ++i)
    if (argv[i] && std::string_view(argv[i]) == "--help") {
      help.assign("");
      print_help();
      return common;
    }

  // Each word is an option's name, then its value unless it is a flag; the value is
  // taken as typed ("--json --plain" gives --json the value "--plain", which it refuses).
  // The one "=" form is --diagnose=json and --about=json: any other word that starts
  // with --diagnose or --about is refused, so "--diagnose:json" is no --diagnose.
  for (int i = 1; i < argc; ++i) {
    const std::string_view text = argv[i] ? argv[i] : "";
    std::string_view name = text;
    for (const char* word : {"--diagnose", "--about"}) {
      if (text.rfind(word, 0) != 0 || text == word) continue;
      if (text != std::string(word) + "=json")
        throw UsageError(in_quotes(text) + " is not " + word + " or " + word + "=json");
      if (text == "--diagnose=json") common.diagnose = DiagnoseFormat::json;
      if (text == "--about=json") common.about_json = true;
      name = word;
    }
    Binding* binding = find(name);
    if (!binding) {
      if (text.empty() || text[0] != '-')
        throw UsageError("Argument " + in_quotes(text) + " does not have an associated option");
      const Binding* near = nearest(text);
      throw UsageError("Invalid option " + in_quotes(text) +
                       (near ? " (did you mean " + near->name + "?)" : ""));
    }
    if (binding->is_flag()) {
      binding->given = std::string();
    } else {
      if (i + 1 == argc)
        throw UsageError("Missing parameter 1 from option " + in_quotes(binding->name));
      binding->given = std::string(argv[++i] ? argv[i] : "");
    }
    ++binding->times;
  }
  // --about and --diagnose render and write nothing, so no other option would mean
  // anything: each stands alone, once (--diagnose --diagnose=json is two answers).
  for (const Binding* word : {&about, &diagnose}) {
    if (!word->given) continue;
    const std::string& name = word->name;
    if (word->times > 1) throw UsageError(name + " is given twice");
    for (const auto& binding : bindings_)
      if (binding->given && binding.get() != word)
        throw UsageError(name + " takes no other option (it renders and writes nothing): " +
                         binding->name + " was given");
    word->assign("");
    return common;
  }
  for (auto& binding : bindings_)
    if (binding->given) binding->assign(*binding->given);

  const glm::ivec2 pixels = parse_size(size, "--size");
  common.width = pixels.x;
  common.height = pixels.y;
  if (!common.plain)  // before any GL work: no layout serves these sizes legibly
    if (const std::optional<std::string> why = captions_refused(pixels.x, pixels.y))
      throw UsageError(*why);
  common.backend = *parse_backend(backend);
  if (device >= 0) {
    if (backend == "egl-surfaceless" || backend == "osmesa")
      throw UsageError("--device selects an EGL device; --backend " + backend + " has none");
    common.device = device;
  }
  if (out == "none") {  // no picture: the frames are drawn for --json alone
    if (json.empty())
      throw UsageError("--out none writes no picture, so nothing at all: give --json FILE");
    if (anim.given)
      throw UsageError("--anim: --out none writes no picture, so no animation either");
    common.picture = false;
  } else if (out.empty()) {
    common.out = std::filesystem::path("out") / (program_ + ".png");
    common.out_is_default = true;  // out/ is made when the outputs are, not before
  } else {
    common.out = out;
  }
  if (common.picture && common.out.filename() == ".png")
    throw UsageError("--out: " + in_quotes(common.out.string()) + " has no name before .png");
  if (common.picture && common.out.extension() != ".png")
    throw UsageError("--out: " + in_quotes(common.out.string()) + " must end in .png");
  if (common.frames < 2)  // a still: what only an animation reads would do nothing
    for (const Binding* animation_only : {&anim, &fps})
      if (animation_only->given)
        throw UsageError(animation_only->name +
                         " is for an animation: give --frames N (N >= 2) too");
  if (!json.empty()) common.json = json;
  if (progress.given && common.frames >= 2)
    throw UsageError(
        "--progress draws one frame of the animation as a still; --frames draws "
        "them all: give one of them");
  for (const Binding* live_only : {&ui_scale, &live_script})
    if (live_only->given && !live.given)
      throw UsageError(live_only->name + " is for the window of --live: give --live too");
  if (live.given)  // a window renders on request, and saves only what is asked
    for (const char* still_only : {"--frames", "--json"})
      if (find(still_only)->given)
        throw UsageError(std::string("--live shows the lesson in a window; ") + still_only +
                         " is for a run that writes files: give one of them");
  return common;
}

std::optional<std::string> CommandLine::given(std::string_view name) const {
  for (const auto& binding : bindings_)
    if (binding->name == name) return binding->given;
  return std::nullopt;
}

}  // namespace hg
