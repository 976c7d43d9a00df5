// Writing files so that a failure never leaves a partial file or clobbers an old one.
//
// Every output is first written under a temporary name in its target directory and
// renamed into place by commit(), after the whole render succeeded. An uncommitted
// Outputs removes its temporary files when it goes out of scope.
#pragma once

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace hg {

namespace fs = std::filesystem;

class Outputs {
 public:
  Outputs() = default;
  ~Outputs();
  Outputs(const Outputs&) = delete;
  Outputs& operator=(const Outputs&) = delete;

  // Reserves `final_path`: returns the temporary file (or directory) to write instead.
  // Throws OutputError naming the path if its directory does not exist or is not
  // writable.
  fs::path file(const fs::path& final_path);
  fs::path directory(const fs::path& final_path);

  // Renames every temporary into place (a directory replaces the old one whole).
  void commit();

 private:
  struct Entry {
    fs::path temporary, final_path;
    bool is_directory;
  };
  std::vector<Entry> entries_;
};

// Writes an 8-bit image as PNG to `path` (a temporary from Outputs). OutputError on failure.
void write_png(const OIIO::ImageBuf& image, const fs::path& path);

// Writes a text file (JSON) to `path` (a temporary from Outputs). OutputError on failure.
void write_text(const std::string& text, const fs::path& path);

// An animated GIF, one frame at a time, at a fixed frame rate.
class GifWriter {
 public:
  GifWriter(const fs::path& path, double fps);
  void add(const OIIO::ImageBuf& frame);
  void close();  // must be called before the file is committed

 private:
  fs::path path_;
  double fps_;
  std::unique_ptr<OIIO::ImageOutput> out_;
  int frames_ = 0;
};

}  // namespace hg
