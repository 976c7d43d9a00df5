// frames_folder.cpp: when a frames folder is homogen's, read from its stamp or its frames.
#include "io/frames_folder.hpp"

#include "io/checked_file.hpp"  // fail, check_place
#include "io/png_check.hpp"     // check_png, for a folder from before the stamp

#include <system_error>

namespace hg {

namespace {

// The hint of every refusal of a frames folder.
constexpr const char* not_ours = " (move it, or choose another --out)";

// A frames folder from before the stamp is homogen's only if it holds frame_NNNN.png
// files alone, each a whole PNG, all of one size: anything else is the user's.
void check_unstamped_frames(const fs::path& folder) {
  std::error_code error;
  std::string first;
  int width = 0, height = 0;
  for (const auto& item : fs::directory_iterator(folder, error)) {
    const std::string file = item.path().filename().string();
    if (!item.is_regular_file(error) || item.is_symlink(error) || !is_frame_name(file))
      fail(folder, "it holds " + file + ", which is not a frame homogen writes" + not_ours);
    const PngCheck png = check_png(item.path());
    if (!png.fault.empty())
      fail(folder, file + " is not a whole PNG image, so not a frame homogen wrote" + not_ours);
    if (!png.rgb8)
      fail(folder,
           file + " is not an 8-bit RGB PNG that decodes whole, as homogen writes" + not_ours);
    const int w = png.width, h = png.height;
    if (first.empty()) {
      first = file, width = w, height = h;
    } else if (w != width || h != height) {
      fail(folder, file + " is " + std::to_string(w) + "x" + std::to_string(h) + " but " +
                       first + " is " + std::to_string(width) + "x" + std::to_string(height) +
                       ": not the frames of one animation" + not_ours);
    }
  }
  if (error) fail(folder, error.message());
}

}  // namespace

bool is_frame_name(const std::string& name) {
  const std::string head = "frame_", tail = ".png";
  if (name.size() != head.size() + 4 + tail.size() || name.rfind(head, 0) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return false;
  for (size_t i = head.size(); i < name.size() - tail.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  return true;
}

std::vector<fs::path> animation_files(const fs::path& folder) {
  return {folder.string() + ".gif", folder.string() + ".mp4"};
}

std::optional<stamp::Stamp> check_frames(const OutputPath& output,
                                         const std::optional<fs::path>& may_create) {
  check_place(output.path, may_create, "it names no folder for the frames");
  std::error_code error;
  const fs::file_status status = fs::symlink_status(output.path, error);
  if (!fs::exists(status)) return std::nullopt;
  if (fs::is_symlink(status))
    fail(output.path, "it is a symbolic link, not a folder of frames homogen wrote");
  if (!fs::is_directory(status)) fail(output.path, "a file of that name is in the way");
  std::optional<stamp::Stamp> old;
  try {
    old = stamp::read(output.path);
  } catch (const std::runtime_error& damaged) {
    fail(output.path, std::string("its stamp ") + damaged.what() + not_ours);
  }
  if (!old) {
    check_unstamped_frames(output.path);
    return old;
  }
  for (const auto& item : fs::directory_iterator(output.path, error)) {
    const std::string file = item.path().filename().string();
    if (file == stamp::file_name) continue;
    const stamp::File* listed = is_frame_name(file) ? old->find(file, true) : nullptr;
    if (!listed || item.is_symlink(error))
      fail(output.path, "it holds " + file + ", which homogen did not write" + not_ours);
    if (!stamp::matches(*listed, item.path()))
      fail(output.path, file + " was changed after homogen wrote it" + not_ours);
  }
  if (error) fail(output.path, error.message());
  return old;
}

void remove_frames(const fs::path& folder) {
  std::error_code error;
  for (const auto& item : fs::directory_iterator(folder, error)) {
    const std::string file = item.path().filename().string();
    if ((is_frame_name(file) || file == stamp::file_name) && !item.is_symlink(error))
      fs::remove(item.path(), error);
  }
  fs::remove(folder, error);  // only if nothing else came to be in it
}

}  // namespace hg
