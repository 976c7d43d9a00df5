// png_process.cpp: homogen-png started, asked and ended (png_process.hpp).
#include "io/png_process.hpp"

#include "base/error.hpp"
#include "io/encoders.hpp"
#include "io/png_process_wire.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>

#include <cstring>
#include <string>
#include <vector>

extern char** environ;

namespace hg {

namespace wire = png_wire;

namespace {

// The running homogen-png: the lesson's end of the socket closed once the PNG is back, its
// exit awaited when the lesson ends (a process not yet asked is stopped first: it has
// nothing left to do).
struct Process {
  std::string path;
  pid_t pid = 0;
  int socket = -1;    // the lesson's end
  int messages = -1;  // what it printed (stdout and stderr), read when it failed
  bool asked = false;

  ~Process() {
    if (pid <= 0) return;
    if (!asked) kill(pid, SIGTERM);
    if (socket >= 0) close(socket);
    waitpid(pid, nullptr, 0);
    close(messages);
  }

  // Why it failed: how it ended, and the first line it printed.
  [[noreturn]] void failed() {
    if (socket >= 0) close(socket);
    socket = -1;
    int status = 0;
    std::string how = "stopped answering";
    if (waitpid(pid, &status, 0) == pid) {
      pid = 0;
      if (WIFEXITED(status)) how = "exited with " + std::to_string(WEXITSTATUS(status));
      if (WIFSIGNALED(status)) how = "was ended by signal " + std::to_string(WTERMSIG(status));
    }
    std::string printed(4096, '\0');
    const ssize_t n = pread(messages, printed.data(), printed.size(), 0);
    printed.resize(n > 0 ? size_t(n) : 0);
    printed = printed.substr(0, printed.find('\n'));
    throw ResourceError("the PNG encoder " + path + " " + how +
                        (printed.empty() ? "" : ": " + one_line(printed)));
  }
};

Process& process() {
  static Process instance;
  return instance;
}

}  // namespace

void start_png_process() {
  Process& p = process();
  if (p.pid > 0) return;
  p.path = encoder_file("homogen-png").string();
  // What it prints goes to a file in memory, which never fills as a pipe would (the
  // loader's LD_DEBUG account of 260 libraries is more than a pipe holds).
  int sockets[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0)
    throw ResourceError("the PNG encoder " + p.path + ": no socket: " + std::strerror(errno));
  const int messages = memfd_create("homogen-png messages", MFD_CLOEXEC);
  if (messages < 0) {
    close(sockets[0]), close(sockets[1]);
    throw ResourceError("the PNG encoder " + p.path +
                        ": no memory file: " + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, messages, 1);
  posix_spawn_file_actions_adddup2(&actions, messages, 2);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], wire::descriptor);
  char* argv[] = {p.path.data(), nullptr};
  const int error = posix_spawn(&p.pid, p.path.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(sockets[1]);
  if (error != 0) {
    p.pid = 0;
    close(sockets[0]), close(messages);
    throw ResourceError("the PNG encoder " + p.path + ": " + std::strerror(error));
  }
  p.socket = sockets[0], p.messages = messages;
}

bool png_process_started() { return process().pid > 0; }

void encode_png_in_process(const Image& image, Sink& sink) {
  Process& p = process();
  p.asked = true;
  const int32_t size[2] = {image.width, image.height};
  const char kind = 'P';
  if (!wire::send_all(p.socket, &kind, 1) || !wire::send_all(p.socket, size, sizeof size) ||
      !wire::send_all(p.socket, image.pixels.data(), image.pixels.size()))
    p.failed();
  char status = 0;
  uint64_t length = 0;
  if (!wire::receive(p.socket, &status, 1) ||
      !wire::receive(p.socket, &length, sizeof length) ||
      length > uint64_t(3 * wire::most_pixels))
    p.failed();
  std::vector<unsigned char> bytes(length);
  if (!wire::receive(p.socket, bytes.data(), bytes.size())) p.failed();
  // A still has one PNG: closed now, the process exits while the lesson writes the file
  // and ends, instead of after it.
  close(p.socket);
  p.socket = -1;
  if (status != '+') throw std::runtime_error(std::string(bytes.begin(), bytes.end()));
  sink.write(bytes.data(), bytes.size());  // a failed write is the sink's to report
}

}  // namespace hg
