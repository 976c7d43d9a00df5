// about.cpp: `program --about=json` started, then its JSON read back (about.hpp).
#include "about.hpp"

#include "shell.hpp"  // shell_word, for the command

#include "base/error.hpp"

#include <sys/wait.h>
#include <cerrno>
#include <cstring>

namespace gallery {

About::About(const std::filesystem::path& program)
    : command_(shell_word(program.string()) + " --about=json"),
      pipe_(popen(command_.c_str(), "r")) {
  if (!pipe_) throw hg::ResourceError("cannot run " + command_ + ": " + std::strerror(errno));
}

About::~About() {
  if (pipe_) pclose(pipe_);
}

hg::json::Value About::read() {
  std::string text;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe_)) > 0;) text.append(buffer, n);
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status != 0 || text.empty())
    throw hg::ResourceError(command_ + " failed (exit status " +
                            std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) +
                            ")");
  try {
    return hg::json::parse(text);
  } catch (const hg::json::ParseError& e) {
    throw hg::ResourceError(command_ + " wrote no JSON: " + e.what());
  }
}

}  // namespace gallery
