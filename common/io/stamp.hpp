// The stamp an animation leaves in its frames folder, STEM/.homogen.json: every file the
// run wrote, in the folder (its frames) and beside it (STEM.gif, STEM.mp4), each with its
// size and a hash of its bytes. It is how a later run knows what is homogen's: the folder
// is replaced, and an animation file that run does not write is removed, only where the
// stamp lists them unchanged (output.hpp). The gallery reads it to show the files of one
// run together.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hg::stamp {

namespace fs = std::filesystem;

inline constexpr const char* file_name = ".homogen.json";

// A file as written: its name (in the folder, or beside it), size and FNV-1a 64 hash.
struct File {
  std::string name;
  std::uintmax_t size = 0;
  std::string hash;  // 16 hex digits
};

struct Stamp {
  std::vector<File> frames;  // frame_NNNN.png in the folder
  std::vector<File> beside;  // STEM.gif, STEM.mp4 beside the folder
  const File* find(std::string_view name, bool in_folder) const;
};

// Reads `path` and describes it under `name`. std::runtime_error if it cannot be read.
File describe(const fs::path& path, std::string name);

// Whether `path` is a regular file with exactly the size and hash `file` records.
bool matches(const File& file, const fs::path& path);

std::string to_text(const Stamp& stamp);

// The stamp in `folder`: nullopt if it has none; std::runtime_error if it is damaged.
std::optional<Stamp> read(const fs::path& folder);

}  // namespace hg::stamp
