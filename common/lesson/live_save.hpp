// live_save.hpp: `s` in a live window: the picture saved to a new file, and the one
// headless command that renders the same still.
#pragma once

#include "base/image.hpp"
#include "lesson/live_state.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hg {

// A word as a POSIX shell reads it back: bare when safe, else in single quotes.
std::string shell_word(const std::string& word);

// The command whose still is the picture shown: `program` and every option that differs
// from its default (the picture's size, --progress included), shell-quoted.
std::string still_command(const std::string& program, const LiveState& state,
                          const std::vector<CommandLine::Binding*>& options);

// Writes `picture` to DIR/ID-live-K.png, K the first free from *count + 1 on (DIR: out/,
// made if missing, or --out's directory), through the checked, atomic output of a still;
// prints the path and `command` on stdout. A failure is shown (state.error) and printed
// on stderr, and nothing is written.
void save_picture(const Image& picture, const std::string& id, const std::string& command,
                  LiveState& state, int* count);

}  // namespace hg
