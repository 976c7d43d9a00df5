// context_probe.cpp: a driver call run in a forked child with a time limit.
#include "gl/context_probe.hpp"

#include "base/error.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>

namespace hg {

namespace {

constexpr size_t output_limit = 65536;  // of a driver's messages, enough for any hint

void write_all(int fd, const std::string& text) {
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += size_t(n);
  }
}

// In the child: stdout and stderr go to `output`; the body's steps and values to
// `report`; a clean failure sends its message. Ends by _exit, never by returning.
[[noreturn]] void run_child(const std::function<void(ProbeReport&)>& body, pid_t parent,
                            int output, int report) {
  // A probe outlives neither the parent nor a parent killed mid-wait (a hung driver).
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(1);
  // The report pipe was made after the output pipe, so it is never fd 1 or 2.
  if (output != STDOUT_FILENO) dup2(output, STDOUT_FILENO);
  if (output != STDERR_FILENO) dup2(output, STDERR_FILENO);
  if (output > STDERR_FILENO) close(output);
  ProbeReport reporter(report);
  int status = 0;
  try {
    body(reporter);
    write_all(report, "done\n");  // a driver's own exit(0) inside the body is no success
  } catch (const std::exception& e) {
    write_all(report, "error:" + one_line(e.what()) + "\n");
    status = 1;
  } catch (...) {
    write_all(report, "error:an exception that is not a std::exception\n");
    status = 1;
  }
  _exit(status);
}

// Reads both pipes until both are closed (the child has exited, and any process it
// forked) or `deadline` passes; false if the deadline came first.
bool read_both(int output_fd, int report_fd, std::string& output, std::string& report,
               std::chrono::steady_clock::time_point deadline) {
  pollfd fds[2] = {{output_fd, POLLIN, 0}, {report_fd, POLLIN, 0}};
  std::string* texts[2] = {&output, &report};
  while (fds[0].fd >= 0 || fds[1].fd >= 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    const int n = poll(fds, 2, int(left.count()));
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) return false;
    if (n < 0) return true;  // cannot wait any more: judge by what was read
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buffer[4096];
      const ssize_t got = read(fds[i].fd, buffer, sizeof buffer);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {
        fds[i].fd = -1;  // end of file: every writer has closed it
        continue;
      }
      if (texts[i]->size() < output_limit) texts[i]->append(buffer, size_t(got));
    }
  }
  return true;
}

}  // namespace

void ProbeReport::step(const std::string& what) {
  write_all(fd_, "step:" + one_line(what) + "\n");
}

void ProbeReport::value(const std::string& key, const std::string& text) {
  write_all(fd_, "value:" + key + "=" + one_line(text) + "\n");
}

bool Probe::has(const std::string& key) const {
  return std::any_of(values.begin(), values.end(),
                     [&](const auto& kv) { return kv.first == key; });
}

std::string Probe::value(const std::string& key) const {
  for (const auto& [name, text] : values)
    if (name == key) return text;
  return "";
}

std::string Probe::why() const {
  switch (end) {
    case End::finished: return "";
    case End::failed:
    case End::not_started: return error;
    case End::crashed: return "the driver crashed (" + signal_name(signal) + ") while " + step;
    case End::timed_out:
      return "the driver hung (no answer in " + std::to_string(timeout.count()) + " s) while " +
             step;
    case End::exited:
      return "the driver exited with status " + std::to_string(status) + " while " + step;
  }
  return "";
}

std::string signal_name(int signal) {
  if (const char* abbreviation = sigabbrev_np(signal)) return std::string("SIG") + abbreviation;
  return "signal " + std::to_string(signal);
}

std::string first_lines(const std::string& output) {
  std::string said;
  size_t start = 0;
  while (start < output.size() && said.size() < 160) {
    size_t end = output.find('\n', start);
    if (end == std::string::npos) end = output.size();
    std::string line = output.substr(start, end - start);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) said += (said.empty() ? "" : " | ") + line;
    start = end + 1;
  }
  if (said.size() > 160) said = said.substr(0, 157) + "...";
  return said;
}

Probe run_probe(const std::function<void(ProbeReport&)>& body, std::chrono::seconds timeout) {
  Probe probe;
  probe.timeout = timeout;
  int output[2], report[2];  // the child's stdout and stderr; its steps and values
  if (pipe2(output, O_CLOEXEC) != 0) {
    probe.error = std::string("no pipe for the probe: ") + std::strerror(errno);
    return probe;
  }
  if (pipe2(report, O_CLOEXEC) != 0) {
    probe.error = std::string("no pipe for the probe: ") + std::strerror(errno);
    close(output[0]);
    close(output[1]);
    return probe;
  }
  const pid_t parent = getpid();
  const pid_t child = fork();
  if (child == 0) {
    close(output[0]);
    close(report[0]);
    run_child(body, parent, output[1], report[1]);
  }
  close(output[1]);
  close(report[1]);
  if (child < 0) {
    probe.error = std::string("cannot fork the probe: ") + std::strerror(errno);
    close(output[0]);
    close(report[0]);
    return probe;
  }
  std::string reports;
  const bool finished = read_both(output[0], report[0], probe.output, reports,
                                  std::chrono::steady_clock::now() + timeout);
  if (!finished) kill(child, SIGKILL);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  close(output[0]);
  close(report[0]);

  bool done = false;
  for (size_t start = 0; start < reports.size();) {
    const size_t end = std::min(reports.find('\n', start), reports.size());
    const std::string line = reports.substr(start, end - start);
    if (line.rfind("step:", 0) == 0) probe.step = line.substr(5);
    if (line.rfind("error:", 0) == 0) probe.error = line.substr(6);
    if (line == "done") done = true;
    if (line.rfind("value:", 0) == 0) {
      const size_t equals = line.find('=');
      if (equals != std::string::npos)
        probe.values.emplace_back(line.substr(6, equals - 6), line.substr(equals + 1));
    }
    start = end + 1;
  }
  if (!finished) {
    probe.end = Probe::End::timed_out;
  } else if (WIFSIGNALED(status)) {
    probe.end = Probe::End::crashed;
    probe.signal = WTERMSIG(status);
  } else if (!probe.error.empty()) {
    probe.end = Probe::End::failed;
  } else if (WEXITSTATUS(status) != 0 || !done) {
    probe.end = Probe::End::exited;
    probe.status = WEXITSTATUS(status);
  } else {
    probe.end = Probe::End::finished;
  }
  return probe;
}

}  // namespace hg
