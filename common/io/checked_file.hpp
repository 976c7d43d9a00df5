// checked_file.hpp: an output file written with every step checked, and where an output
// may go; private to io/, shared by the transaction (output.cpp) and frames_folder.cpp.
#pragma once

#include "base/sink.hpp"  // Sink
#include "io/output.hpp"  // OutputPath, fs

#include <fcntl.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <optional>
#include <string>

namespace hg {

// "cannot write PATH: why", as an OutputError.
[[noreturn]] void fail(const fs::path& path, const std::string& why);
std::string why(int error);  // the words of an errno value

fs::path directory_of(const fs::path& path);  // "." for a path with no directory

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

// Checks where one output goes: it has a name of its own (`unnamed` says so otherwise),
// and its directory is present (or the one the plan may create), a directory, writable.
void check_place(const fs::path& output, const std::optional<fs::path>& may_create,
                 const char* unnamed);

// Checks where a file output goes (check_place), and that it replaces a regular file
// only, if any.
void check_file(const OutputPath& output, const std::optional<fs::path>& may_create);

}  // namespace hg
