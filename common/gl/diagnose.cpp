// diagnose.cpp: --diagnose: the report gathered, then written on stdout as text or JSON.
#include "gl/diagnose.hpp"

#include "base/error.hpp"
#include "gl/diagnose_report.hpp"  // diagnosis, any_works
#include "gl/diagnose_text.hpp"    // text_form
#include "io/json.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace hg {

namespace {

// Writes all of `text` on stdout, or says why not: a closed stdout, a full disk.
void write_stdout(const std::string& text) {
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = write(STDOUT_FILENO, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw OutputError(std::string("cannot write the diagnosis to stdout: ") +
                        (n < 0 ? std::strerror(errno) : "nothing was written"));
    done += size_t(n);
  }
  // A file on a full disk may take the bytes and fail later: flushed here, where it is told.
  struct stat file {};
  if (fstat(STDOUT_FILENO, &file) == 0 && S_ISREG(file.st_mode) && fsync(STDOUT_FILENO) != 0 &&
      errno != EINVAL)
    throw OutputError(std::string("cannot write the diagnosis to stdout: ") +
                      std::strerror(errno));
}

}  // namespace

int diagnose(const std::string& program, DiagnoseFormat format) {
  // Checked first: a probe's pipe would otherwise take a closed stdout's descriptor.
  const int mode = fcntl(STDOUT_FILENO, F_GETFL);
  if (mode < 0) throw OutputError("cannot write the diagnosis: stdout is closed");
  if ((mode & O_ACCMODE) == O_RDONLY)
    throw OutputError("cannot write the diagnosis: stdout is open for reading only");
  const json::Value report = diagnosis(program);
  write_stdout(format == DiagnoseFormat::json ? json::dump(report) : text_form(report));
  return any_works(report.at("backends")) ? int(Exit::ok) : int(Exit::no_context);
}

}  // namespace hg
