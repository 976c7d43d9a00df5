// live_save.cpp: `s` in a live window: a new PNG and the command that renders it.
#include "lesson/live_save.hpp"

#include "base/error.hpp"
#include "io/output.hpp"

#include <iostream>

namespace hg {

namespace fs = std::filesystem;

std::string shell_word(const std::string& word) {
  const bool bare = !word.empty() && word.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-+=.,/:@%") == std::string::npos;
  if (bare) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string still_command(const std::string& program, const LiveState& state,
                          const std::vector<CommandLine::Binding*>& options) {
  const CommonOptions& common = state.options;
  std::string line = shell_word(program);
  const auto add = [&line](const std::string& word) { line += " " + shell_word(word); };
  if (common.width != 1280 || common.height != 720) {
    add("--size");
    add(std::to_string(common.width) + "x" + std::to_string(common.height));
  }
  if (common.samples_given) add("--samples"), add(std::to_string(common.samples));
  if (common.lang != "en") add("--lang"), add(common.lang);
  if (common.plain) add("--plain");
  if (state.progress) add("--progress"), add(exact_text(*state.progress));
  for (CommandLine::Binding* option : options) {
    const std::string now = option->current();
    if (now == option->default_text) continue;
    add(option->name);
    if (option->control != Control::flag)
      add(now);
    else if (now.empty())
      add("off");
  }
  return line;
}

void save_picture(const Image& picture, const std::string& id, const std::string& command,
                  LiveState& state, int* count) {
  const CommonOptions& common = state.options;
  const fs::path dir = common.out_is_default ? fs::path("out") : common.out.parent_path();
  fs::path file;
  do file = dir / (id + "-live-" + std::to_string(++*count) + ".png");
  while (fs::exists(fs::symlink_status(file)));
  OutputPlan plan;
  plan.files.push_back({"s", file});
  if (common.out_is_default) plan.may_create = dir;
  try {
    Outputs outputs(plan);
    outputs.write_png(file, picture);
    outputs.commit();
    std::cout << "saved " << file.string() << "\n  the same picture: " << command << std::endl;
    state.error.clear();
  } catch (const Error& failed) {
    state.error = one_line(failed.what());
    std::cerr << id << ": " << state.error << "\n";
  }
}

}  // namespace hg
