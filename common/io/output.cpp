#include "io/output.hpp"

#include "base/error.hpp"
#include "io/png_check.hpp"
#include "io/signals.hpp"
#include "io/stamp.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace hg {

namespace {

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
  throw OutputError("cannot write " + path.string() + ": " + why);
}

std::string why(int error) { return std::strerror(error); }

// frame_NNNN.png, four digits, as write_frame() names a frame (--frames is at most 600).
bool is_frame_name(const std::string& name) {
  const std::string head = "frame_", tail = ".png";
  if (name.size() != head.size() + 4 + tail.size() || name.rfind(head, 0) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return false;
  for (size_t i = head.size(); i < name.size() - tail.size(); ++i)
    if (name[i] < '0' || name[i] > '9') return false;
  return true;
}

// The animation files an animation's folder STEM/ owns beside it: STEM.gif, STEM.mp4.
std::vector<fs::path> animation_files(const fs::path& folder) {
  return {folder.string() + ".gif", folder.string() + ".mp4"};
}

fs::path directory_of(const fs::path& path) {
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

// "dir/.NAME.homogen-XXXXXX": hidden, beside the output so that rename() stays atomic, and
// recognisable after a SIGKILL. A long NAME is shortened (at a UTF-8 character boundary) so
// that the temporary fits the 255 bytes a file name may have.
std::string temporary_template(const fs::path& final_path) {
  std::string name = final_path.filename().string();
  const size_t room = 255 - std::strlen("..homogen-XXXXXX");
  if (name.size() > room) {
    size_t cut = room;
    while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
    name.resize(cut);
  }
  return (directory_of(final_path) / ("." + name + ".homogen-XXXXXX")).string();
}

// mkstemp and mkdtemp make private files; outputs get the usual umask permissions.
mode_t published(mode_t mode) {
  const mode_t mask = umask(0);
  umask(mask);
  return mode & ~mask;
}

// Makes an empty temporary file or folder beside `final_path` (temporary_template) and
// returns its name; OutputError naming `final_path` if it cannot.
std::string make_temporary(const fs::path& final_path, signals::Kind kind) {
  std::string name = temporary_template(final_path);
  if (kind == signals::Kind::folder) {
    if (!mkdtemp(name.data())) fail(final_path, why(errno));
    chmod(name.c_str(), published(0777));
  } else {
    const int fd = mkstemp(name.data());
    if (fd < 0) fail(final_path, why(errno));
    fchmod(fd, published(0666));
    close(fd);
  }
  return name;
}

// Flushes a directory's entries to disk. Filesystems that cannot (EINVAL) have nothing
// to flush.
int sync_directory(const fs::path& dir) {
  const int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  const int error = fsync(fd) == 0 || errno == EINVAL ? 0 : errno;
  close(fd);
  return error;
}

// A file being written: every write checked, fsync'ed and closed by finish(), which
// throws an OutputError naming the output (`shown`), not its temporary. The encoders
// write through it as a Sink, so their writes are checked too.
class CheckedFile : public Sink {
 public:
  CheckedFile(const fs::path& path, fs::path shown, int flags) : shown_(std::move(shown)) {
    fd_ = open(path.c_str(), O_WRONLY | O_CLOEXEC | flags, 0666);
    if (fd_ < 0) fail(shown_, why(errno));
  }
  ~CheckedFile() override {
    if (fd_ >= 0) ::close(fd_);
  }
  size_t write(const void* data, size_t size) override {
    size_t done = 0;
    while (error_ == 0 && done < size) {
      const ssize_t n = ::pwrite(fd_, static_cast<const char*>(data) + done, size - done,
                                 off_t(position_ + int64_t(done)));
      if (n > 0)
        done += size_t(n);
      else if (n < 0 && errno != EINTR)
        error_ = errno;
    }
    position_ += int64_t(done);
    size_ = std::max(size_, position_);
    return done;
  }
  bool seek(int64_t position) override {
    if (position < 0) return false;
    position_ = position;
    return true;
  }
  int64_t tell() const override { return position_; }
  int64_t size() const override { return size_; }

  const fs::path& shown() const { return shown_; }
  // A write error seen so far (say it before OpenImageIO's own account of it).
  void check() const {
    if (error_) fail(shown_, why(error_));
  }
  void finish() {
    if (error_ == 0 && fsync(fd_) != 0) error_ = errno;
    if (::close(fd_) != 0 && error_ == 0) error_ = errno;
    fd_ = -1;
    check();
  }

 private:
  fs::path shown_;
  int fd_ = -1;
  int error_ = 0;
  int64_t position_ = 0, size_ = 0;
};

void encode_png(const Image& image, CheckedFile& file) {
  const Encoders& png = encoders();  // a module that will not load is no write error
  try {
    png.write_png(image, file);
  } catch (const std::runtime_error& error) {
    file.check();  // a write error is the better account
    fail(file.shown(), error.what());
  }
  file.check();
  file.finish();
}

// Checks where one output goes: it has a name of its own (`unnamed` says so otherwise),
// and its directory is present (or the one the plan may create), a directory, writable.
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

// The name an output will have, with symbolic links and ".." resolved in its directory:
// two outputs collide exactly when their keys are equal.
fs::path key_of(const fs::path& output) {
  std::error_code error;
  fs::path dir = fs::weakly_canonical(fs::absolute(directory_of(output)), error);
  if (error) dir = fs::absolute(directory_of(output)).lexically_normal();
  return dir / output.filename();
}

bool is_inside(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return i != inner.end();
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

// A frames folder is replaced only if it is new or homogen's own (output.hpp). Returns
// its stamp, if it has one.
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

// Removes an old frames folder that check_frames() found to be homogen's.
void remove_frames(const fs::path& folder) {
  std::error_code error;
  for (const auto& item : fs::directory_iterator(folder, error)) {
    const std::string file = item.path().filename().string();
    if ((is_frame_name(file) || file == stamp::file_name) && !item.is_symlink(error))
      fs::remove(item.path(), error);
  }
  fs::remove(folder, error);  // only if nothing else came to be in it
}

// "--json x.gif", or "x.gif (the GIF that --out x.png implies)".
std::string named(const OutputPath& output) {
  if (output.implied.empty()) return output.option + " " + output.path.string();
  return output.path.string() + " (" + output.implied + ")";
}

}  // namespace

Outputs::Outputs(const OutputPlan& plan) {
  std::vector<std::pair<const OutputPath*, fs::path>> keys;
  for (const OutputPath& file : plan.files) {
    check_file(file, plan.may_create);
    keys.emplace_back(&file, key_of(file.path));
  }
  std::optional<stamp::Stamp> old_stamp;
  if (plan.frames) {
    old_stamp = check_frames(*plan.frames, plan.may_create);
    keys.emplace_back(&*plan.frames, key_of(plan.frames->path));
  }
  for (size_t i = 0; i < keys.size(); ++i)
    for (size_t j = 0; j < i; ++j) {
      const auto& [a, a_key] = keys[j];
      const auto& [b, b_key] = keys[i];
      if (a_key == b_key) throw OutputError(named(*b) + " is the same file as " + named(*a));
      if (is_inside(a_key, b_key) || is_inside(b_key, a_key))
        throw OutputError(named(*b) + " and " + named(*a) + " are one inside the other");
    }

  // An earlier run's animation files that this run does not write.
  if (plan.frames)
    for (const fs::path& file : animation_files(plan.frames->path)) {
      std::error_code error;
      const bool written = std::any_of(keys.begin(), keys.end(), [&](const auto& key) {
        return key.second == key_of(file);
      });
      if (written || !fs::exists(fs::symlink_status(file, error))) continue;
      const stamp::File* listed =
          old_stamp ? old_stamp->find(file.filename().string(), false) : nullptr;
      if (listed && stamp::matches(*listed, file))
        stale_.push_back({file, *listed});
      else
        leftovers_.push_back(file);
    }

  try {
    if (plan.may_create && !fs::exists(*plan.may_create)) {
      std::error_code error;
      if (!fs::create_directory(*plan.may_create, error))
        fail(*plan.may_create, error ? error.message() : "it appeared meanwhile");
      made_directory_ = *plan.may_create;
      made_watch_ = signals::watch(*made_directory_, signals::Kind::made_folder);
    }
    const auto reserve = [this](const OutputPath& output, signals::Kind kind) {
      const std::string name = make_temporary(output.path, kind);
      entries_.push_back({output.path, name, kind, signals::watch(name, kind)});
    };
    for (const OutputPath& file : plan.files) reserve(file, signals::Kind::file);
    if (plan.frames) reserve(*plan.frames, signals::Kind::folder);
  } catch (...) {
    discard_temporaries();
    throw;
  }
}

Outputs::~Outputs() { discard_temporaries(); }

void Outputs::discard_temporaries() {
  for (const Entry& e : entries_) {
    signals::remove_temporary(e.temporary.c_str(), e.kind);
    signals::forget(e.watch);
  }
  entries_.clear();
  if (made_directory_) {
    signals::remove_temporary(made_directory_->c_str(), signals::Kind::made_folder);
    signals::forget(made_watch_);
    made_directory_.reset();
  }
}

const Outputs::Entry& Outputs::entry(const fs::path& final_path) const {
  for (const Entry& e : entries_)
    if (e.final_path == final_path) return e;
  throw std::logic_error("no output " + final_path.string() + " was planned");
}

void Outputs::write_text(const fs::path& file, std::string_view text) {
  CheckedFile out(entry(file).temporary, file, O_TRUNC);
  out.write(text.data(), text.size());
  out.finish();
}

void Outputs::write_png(const fs::path& file, const Image& image) {
  CheckedFile out(entry(file).temporary, file, O_TRUNC);
  encode_png(image, out);
}

void Outputs::write_frame(int index, const Image& image) {
  for (const Entry& e : entries_) {
    if (!e.is_folder()) continue;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", index);
    CheckedFile out(e.temporary / name, e.final_path / name, O_CREAT | O_EXCL);
    encode_png(image, out);
    return;
  }
  throw std::logic_error("no frames folder was planned");
}

struct Outputs::Animation::File : CheckedFile {
  using CheckedFile::CheckedFile;
};

Outputs::Animation Outputs::animation(const fs::path& file, double fps) {
  const std::string extension = file.extension().string();
  if (extension != ".gif" && extension != ".mp4")
    throw std::logic_error("no animation format for " + file.string());
  return Animation(std::make_unique<Animation::File>(entry(file).temporary, file, O_TRUNC),
                   extension.substr(1), fps);
}

Outputs::Animation::Animation(std::unique_ptr<File> file, std::string format, double fps)
    : file_(std::move(file)), format_(std::move(format)), fps_(fps) {}

Outputs::Animation::Animation(Animation&&) noexcept = default;
Outputs::Animation::~Animation() = default;

void Outputs::Animation::add(const Image& frame) {
  const Encoders& encoder = encoders();  // a module that will not load is no write error
  try {
    if (!writer_) writer_ = encoder.animation(format_, *file_, frame.width, frame.height, fps_);
    writer_->add(frame);
  } catch (const std::runtime_error& error) {
    file_->check();  // a write error is the better account
    fail(file_->shown(), error.what());
  }
  file_->check();
}

void Outputs::Animation::close() {
  try {
    if (writer_) writer_->close();
  } catch (const std::runtime_error& error) {
    file_->check();
    fail(file_->shown(), error.what());
  }
  file_->finish();
}

// STEM/.homogen.json in the folder's temporary: its frames, and the animation files
// beside it, as they will be once in place.
void Outputs::write_stamp(const Entry& folder) const {
  stamp::Stamp written;
  std::vector<fs::path> frames;
  std::error_code error;
  for (const auto& item : fs::directory_iterator(folder.temporary, error))
    if (is_frame_name(item.path().filename().string())) frames.push_back(item.path());
  if (error) fail(folder.final_path, error.message());
  std::sort(frames.begin(), frames.end());
  const std::vector<fs::path> beside = animation_files(folder.final_path);
  try {
    for (const fs::path& frame : frames)
      written.frames.push_back(stamp::describe(frame, frame.filename().string()));
    for (const Entry& e : entries_)
      if (std::find(beside.begin(), beside.end(), e.final_path) != beside.end())
        written.beside.push_back(
            stamp::describe(e.temporary, e.final_path.filename().string()));
  } catch (const std::runtime_error& unreadable) {
    fail(folder.final_path, unreadable.what());
  }
  CheckedFile out(folder.temporary / stamp::file_name, folder.final_path / stamp::file_name,
                  O_CREAT | O_EXCL);
  const std::string text = stamp::to_text(written);
  out.write(text.data(), text.size());
  out.finish();
}

void Outputs::commit() {
  signals::Deferred interrupts_wait;  // until every output is in place, or none
  for (const Entry& e : entries_)
    if (e.is_folder()) {
      write_stamp(e);
      if (const int error = sync_directory(e.temporary)) fail(e.final_path, why(error));
    }

  // How each output took its place, so that it can be undone.
  enum class How { fresh, exchanged, moved };
  struct Placed {
    const Entry* entry;
    How how;
    fs::path old;  // where the old version is now (exchanged: at the temporary's name)
  };
  std::vector<Placed> placed;
  const auto undo = [&placed] {
    for (auto p = placed.rbegin(); p != placed.rend(); ++p) {
      const char* target = p->entry->final_path.c_str();
      if (p->how == How::exchanged)
        renameat2(AT_FDCWD, p->old.c_str(), AT_FDCWD, target, RENAME_EXCHANGE);
      else
        std::rename(target, p->entry->temporary.c_str());
      if (p->how == How::moved) std::rename(p->old.c_str(), target);
    }
  };
  for (const Entry& e : entries_) {
    const char* from = e.temporary.c_str();
    const char* to = e.final_path.c_str();
    struct stat existing;
    try {
      if (lstat(to, &existing) != 0) {
        if (std::rename(from, to) != 0) fail(e.final_path, why(errno));
        placed.push_back({&e, How::fresh, {}});
      } else if (renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_EXCHANGE) == 0) {
        placed.push_back({&e, How::exchanged, e.temporary});
      } else if (errno == EINVAL || errno == ENOSYS || errno == EOPNOTSUPP) {
        // No atomic exchange on this filesystem (e.g. FAT, NFS): move the old one to a
        // reserved name of its own, then the new one in, then back if that fails.
        const std::string old = make_temporary(e.final_path, e.kind);
        if (std::rename(to, old.c_str()) != 0) {
          const int error = errno;
          signals::remove_temporary(old.c_str(), e.kind);
          fail(e.final_path, why(error));
        }
        if (std::rename(from, to) != 0) {
          const int error = errno;
          std::rename(old.c_str(), to);
          fail(e.final_path, why(error));
        }
        placed.push_back({&e, How::moved, old});
      } else {
        fail(e.final_path, why(errno));
      }
    } catch (...) {
      undo();
      throw;
    }
  }

  // Every output is in place: make the new names durable, then drop the old versions.
  std::vector<fs::path> directories;
  for (const Placed& p : placed) {
    const fs::path dir = directory_of(p.entry->final_path);
    if (std::find(directories.begin(), directories.end(), dir) == directories.end())
      directories.push_back(dir);
  }
  for (const fs::path& dir : directories) sync_directory(dir);
  for (const Placed& p : placed) {
    if (p.how != How::fresh) {
      if (p.entry->is_folder())
        remove_frames(p.old);
      else
        std::remove(p.old.c_str());
    }
    signals::forget(p.entry->watch);
  }
  for (const Stale& file : stale_)  // unless it changed since the plan was checked
    if (stamp::matches(file.as_written, file.path)) std::remove(file.path.c_str());
  entries_.clear();
  signals::forget(made_watch_);
  made_directory_.reset();
}

}  // namespace hg
