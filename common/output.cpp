#include "output.hpp"

#include "error.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace hg {

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
  throw OutputError("cannot write " + path.string() + ": " + why);
}

// "dir/.name.XXXXXX": hidden, in the target directory so rename() stays atomic. The
// directory must exist already: outputs never create directories on their own.
std::string temporary_template(const fs::path& final_path) {
  const fs::path dir = final_path.parent_path().empty() ? "." : final_path.parent_path();
  std::error_code error;
  if (!fs::is_directory(dir, error)) fail(final_path, "no directory " + dir.string());
  return (dir / ("." + final_path.filename().string() + ".XXXXXX")).string();
}

// mkstemp and mkdtemp make private files; outputs get the usual umask permissions.
void publish_permissions(const std::string& name, mode_t mode) {
  const mode_t mask = umask(0);
  umask(mask);
  chmod(name.c_str(), mode & ~mask);
}

}  // namespace

fs::path Outputs::file(const fs::path& final_path) {
  std::error_code error;
  if (fs::is_directory(final_path, error)) fail(final_path, "it is a directory");
  std::string name = temporary_template(final_path);
  const int fd = mkstemp(name.data());
  if (fd < 0) fail(final_path, std::strerror(errno));
  close(fd);
  publish_permissions(name, 0666);
  entries_.push_back({name, final_path, false});
  return name;
}

fs::path Outputs::directory(const fs::path& final_path) {
  std::error_code error;
  if (fs::exists(final_path, error) && !fs::is_directory(final_path, error))
    fail(final_path, "a file of that name is in the way");
  std::string name = temporary_template(final_path);
  if (!mkdtemp(name.data())) fail(final_path, std::strerror(errno));
  publish_permissions(name, 0777);
  entries_.push_back({name, final_path, true});
  return name;
}

void Outputs::commit() {
  for (Entry& entry : entries_) {
    std::error_code error;
    if (entry.is_directory && fs::exists(entry.final_path)) {
      // rename() cannot replace a non-empty directory: move the old one aside first.
      std::string old = temporary_template(entry.final_path);
      if (!mkdtemp(old.data())) fail(entry.final_path, std::strerror(errno));
      fs::rename(entry.final_path, fs::path(old) / "old", error);
      if (error) fail(entry.final_path, error.message());
      fs::rename(entry.temporary, entry.final_path, error);
      fs::remove_all(old);
    } else {
      fs::rename(entry.temporary, entry.final_path, error);
    }
    if (error) fail(entry.final_path, error.message());
    entry.temporary.clear();
  }
  entries_.clear();
}

Outputs::~Outputs() {
  for (const Entry& entry : entries_) {
    std::error_code ignored;  // cleaning up after a failure that is already reported
    if (!entry.temporary.empty()) fs::remove_all(entry.temporary, ignored);
  }
}

void write_png(const OIIO::ImageBuf& image, const fs::path& path) {
  auto out = OIIO::ImageOutput::create("png");
  if (!out) fail(path, "OpenImageIO has no PNG writer");
  OIIO::ImageSpec spec = image.spec();
  spec.attribute("png:compressionLevel", 6);
  if (!out->open(path.string(), spec) || !image.write(out.get()) || !out->close())
    fail(path, out->geterror());
}

void write_text(const std::string& text, const fs::path& path) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << text;
  file.close();
  if (!file) fail(path, std::strerror(errno));
}

GifWriter::GifWriter(const fs::path& path, double fps) : path_(path), fps_(fps) {
  out_ = OIIO::ImageOutput::create("gif");
  if (!out_) fail(path, "OpenImageIO has no GIF writer");
}

void GifWriter::add(const OIIO::ImageBuf& frame) {
  OIIO::ImageSpec spec = frame.spec();
  // GIF delays are whole centiseconds: the rate is stored as 100 / round(100 / fps).
  const int rate[2] = {100, int(std::lround(100.0 / fps_))};
  spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
  spec.attribute("gif:LoopCount", 0);  // loop forever, as on a slide
  const auto mode =
      frames_ == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage;
  if (!out_->open(path_.string(), spec, mode) || !frame.write(out_.get()))
    fail(path_, out_->geterror());
  ++frames_;
}

void GifWriter::close() {
  if (!out_->close()) fail(path_, out_->geterror());
}

}  // namespace hg
