// output.cpp: the output transaction: the plan checked, the temporaries, the commit.
#include "io/output.hpp"

#include "base/error.hpp"
#include "io/checked_file.hpp"   // CheckedFile, fail, why, check_file
#include "io/frames_folder.hpp"  // check_frames, is_frame_name, animation_files, remove_frames
#include "io/png_process.hpp"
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

void encode_png(const Image& image, CheckedFile& file) {
  // A still's encoder process, else the module: one that will not start, load or answer
  // is no write error, but its own (exit 4).
  const Encoders* module = png_process_started() ? nullptr : &encoders();
  try {
    if (module)
      module->write_png(image, file);
    else
      encode_png_in_process(image, file);
  } catch (const Error&) {
    throw;
  } catch (const std::runtime_error& error) {
    file.check();  // a write error is the better account
    fail(file.shown(), error.what());
  }
  file.check();
  file.finish();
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
