// frames_folder.hpp: an animation's frames folder STEM/ and the files it owns beside it:
// which folder is homogen's to replace (output.hpp), its frames' names, its removal.
#pragma once

#include "io/output.hpp"  // OutputPath, fs
#include "io/stamp.hpp"   // stamp::Stamp

#include <optional>
#include <string>
#include <vector>

namespace hg {

// frame_NNNN.png, four digits, as write_frame() names a frame (--frames is at most 600).
bool is_frame_name(const std::string& name);

// The animation files an animation's folder STEM/ owns beside it: STEM.gif, STEM.mp4.
std::vector<fs::path> animation_files(const fs::path& folder);

// A frames folder is replaced only if it is new or homogen's own (output.hpp). Returns
// its stamp, if it has one.
std::optional<stamp::Stamp> check_frames(const OutputPath& output,
                                         const std::optional<fs::path>& may_create);

// Removes an old frames folder that check_frames() found to be homogen's.
void remove_frames(const fs::path& folder);

}  // namespace hg
