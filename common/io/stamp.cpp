// stamp.cpp: the stamp an animation leaves in its frames folder.
#include "io/stamp.hpp"

#include "io/json.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace hg::stamp {

namespace {

// FNV-1a, 64 bits: not a defence against forgery, a check that the bytes are the ones
// written (a user's edit, a copy from elsewhere, a later run).
std::string hash_of(const fs::path& path, std::uintmax_t& size) {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(path.c_str(), "rb"),
                                                           std::fclose);
  if (!in) throw std::runtime_error(path.string() + ": " + std::strerror(errno));
  std::uint64_t hash = 0xcbf29ce484222325u;
  size = 0;
  unsigned char buffer[1 << 16];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, in.get())) > 0; size += n)
    for (size_t i = 0; i < n; ++i) hash = (hash ^ buffer[i]) * 0x100000001b3u;
  if (std::ferror(in.get())) throw std::runtime_error(path.string() + ": cannot be read");
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

json::Value to_json(const std::vector<File>& files) {
  json::Value list = json::Value::array();
  for (const File& f : files)
    list.push_back(
        json::Value::object({{"name", f.name}, {"size", f.size}, {"fnv1a64", f.hash}}));
  return list;
}

std::vector<File> from_json(const json::Value& list) {
  if (!list.is_array()) throw std::runtime_error("not a list");
  std::vector<File> files;
  for (const json::Value& f : list)
    files.push_back({f.at("name").get<std::string>(), f.at("size").get<std::uintmax_t>(),
                     f.at("fnv1a64").get<std::string>()});
  return files;
}

}  // namespace

const File* Stamp::find(std::string_view name, bool in_folder) const {
  for (const File& f : in_folder ? frames : beside)
    if (f.name == name) return &f;
  return nullptr;
}

File describe(const fs::path& path, std::string name) {
  File file{std::move(name), 0, {}};
  file.hash = hash_of(path, file.size);
  return file;
}

bool matches(const File& file, const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(fs::symlink_status(path, error)) ||
      fs::file_size(path, error) != file.size)
    return false;
  try {
    std::uintmax_t size = 0;
    return hash_of(path, size) == file.hash && size == file.size;
  } catch (const std::runtime_error&) {
    return false;
  }
}

std::string to_text(const Stamp& stamp) {
  return json::dump(json::Value::object({{"homogen", "frames stamp"},
                                         {"frames", to_json(stamp.frames)},
                                         {"beside", to_json(stamp.beside)}}));
}

std::optional<Stamp> read(const fs::path& folder) {
  const fs::path path = folder / file_name;
  std::error_code error;
  if (!fs::exists(fs::symlink_status(path, error))) return std::nullopt;
  if (!fs::is_regular_file(fs::symlink_status(path, error)))
    throw std::runtime_error(std::string(file_name) + " is not a file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error(std::string(file_name) + " cannot be read");
  try {
    const json::Value value = json::parse(text.str());
    if (value.at("homogen") != "frames stamp") throw std::runtime_error("not a stamp");
    return Stamp{from_json(value.at("frames")), from_json(value.at("beside"))};
  } catch (const std::exception&) {
    throw std::runtime_error(std::string(file_name) + " is damaged");
  }
}

}  // namespace hg::stamp
