// checked_file.cpp: the failure that names an output, and the checks of where one goes.
#include "io/checked_file.hpp"

#include "base/error.hpp"

#include <unistd.h>
#include <cstring>

namespace hg {

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
  throw OutputError("cannot write " + path.string() + ": " + why);
}

std::string why(int error) { return std::strerror(error); }

fs::path directory_of(const fs::path& path) {
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

void check_place(const fs::path& output, const std::optional<fs::path>& may_create,
                 const char* unnamed) {
  const fs::path name = output.filename();
  if (name.empty() || name == "." || name == "..") fail(output, unnamed);
  const fs::path dir = directory_of(output);
  std::error_code error;
  if (!fs::exists(dir, error)) {
    if (may_create && dir.lexically_normal() == may_create->lexically_normal()) return;
    fail(output, "no directory " + dir.string());
  }
  if (!fs::is_directory(dir, error)) fail(output, dir.string() + " is not a directory");
  if (access(dir.c_str(), W_OK | X_OK) != 0) fail(output, why(errno));
}

void check_file(const OutputPath& output, const std::optional<fs::path>& may_create) {
  check_place(output.path, may_create, "it names no file");
  // Only a regular file is replaced: never a device such as /dev/null (root could write
  // there), a FIFO, or a symbolic link (the link is the user's; its target may be anywhere).
  std::error_code error;
  const fs::file_status status = fs::symlink_status(output.path, error);
  if (fs::is_directory(status)) fail(output.path, "it is a directory");
  if (fs::is_symlink(status))
    fail(output.path, "it is a symbolic link (give the path of the file it points to)");
  if (fs::exists(status) && !fs::is_regular_file(status))
    fail(output.path, "it is not a regular file");
}

}  // namespace hg
