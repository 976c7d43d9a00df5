// A driver call run where its crash cannot end the program: in a forked child.
//
// A broken driver does not always fail, it may crash or hang the process that calls it
// (docs/HEADLESS.md, "Faults"), and a crash cannot be caught. A probe runs such calls in a
// forked child that announces each step before trying it and reports what it learns; the
// parent waits a bounded time and turns the child's end (finished, failed, killed by a
// signal, silent past the timeout) into a Probe. Used by the OSMesa backend before it
// makes its context, and by --diagnose for every backend (diagnose.hpp).
//
// Fork only where no driver has run in this process yet: a driver's threads do not
// survive a fork, and its locks may be held by them.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace hg {

// What the child tells the parent, one line at a time, each written at once.
class ProbeReport {
 public:
  explicit ProbeReport(int fd) : fd_(fd) {}
  void step(const std::string& what);  // about to try `what`: a crash is pinned to it
  void value(const std::string& key, const std::string& text);  // something learnt

 private:
  int fd_;
};

struct Probe {
  enum class End {
    finished,     // the body returned
    failed,       // the body threw: `error` is its message
    crashed,      // killed by `signal`
    timed_out,    // no end within `timeout`: killed
    exited,       // ended by exit(`status`) somewhere in the driver
    not_started,  // no pipe or no fork: `error` says why
  };
  End end = End::not_started;
  std::string step = "starting";  // the last step announced
  std::string error;
  int signal = 0;
  int status = 0;
  std::chrono::seconds timeout{0};
  std::vector<std::pair<std::string, std::string>> values;  // in the order reported
  std::string output;  // what the child printed on stdout and stderr (Mesa's messages)

  bool ok() const { return end == End::finished; }
  bool has(const std::string& key) const;
  std::string value(const std::string& key) const;  // "" where not reported
  // Why it did not finish, one line: "the driver crashed (SIGSEGV) while making ...";
  // for `failed` and `not_started`, the error itself.
  std::string why() const;
};

// Runs `body` in a forked child for at most `timeout`. The child's stdout and stderr are
// captured (a driver's messages never reach the user's terminal or a diagnosis on stdout),
// it dies with the parent, and it exits without running destructors or atexit handlers,
// which belong to the parent (staged outputs, stdio buffers).
Probe run_probe(const std::function<void(ProbeReport&)>& body, std::chrono::seconds timeout);

// "SIGSEGV" for 11.
std::string signal_name(int signal);

// The first lines a driver printed, joined into one and cut short: a hint, not a log.
std::string first_lines(const std::string& output);

}  // namespace hg
