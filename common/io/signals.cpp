// signals.cpp: an interrupt or crash: the temporaries removed, one line on stderr.
#include "io/signals.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>

namespace hg::signals {

namespace {

// Everything the handler reads is fixed-size and set before it can run.
struct Slot {
  std::atomic<int> kind{-1};  // -1: free, else a Kind
  char path[PATH_MAX];
};
Slot slots[16];
char program_name[128];
pid_t owner = 0;                     // a forked child (a driver probe) leaves files alone
std::atomic<bool> deferring{false};  // inside a Deferred: note the signal, act later
std::atomic<int> pending{0};

constexpr int interrupts[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
constexpr int crashes[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

const char* name_of(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    case SIGQUIT: return "SIGQUIT";
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGABRT: return "SIGABRT";
    default: return "a signal";
  }
}

bool is_interrupt(int signal) {
  for (int s : interrupts)
    if (s == signal) return true;
  return false;
}

void say(const char* text) {
  size_t n = 0;
  while (text[n]) ++n;
  while (n > 0) {
    const ssize_t written = write(STDERR_FILENO, text, n);
    if (written <= 0) return;
    text += written;
    n -= size_t(written);
  }
}

// Removes what is watched, says the one line, and ends the process by the signal itself.
void finish(int signal) {
  bool removed = false;
  if (getpid() == owner) {
    for (Slot& slot : slots) {
      const int kind = slot.kind.exchange(-1);
      if (kind < 0) continue;
      remove_temporary(slot.path, Kind(kind));
      removed = removed || Kind(kind) != Kind::made_folder;
    }
    say(program_name);
    say(is_interrupt(signal) ? ": interrupted by " : ": crashed with ");
    say(name_of(signal));
    say(removed ? "; no output was changed\n" : "\n");
  }
  struct sigaction fallback = {};
  fallback.sa_handler = SIG_DFL;
  sigaction(signal, &fallback, nullptr);
  sigset_t only;
  sigemptyset(&only);
  sigaddset(&only, signal);
  pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
  raise(signal);
  _exit(128 + signal);  // where raising it did not end the process
}

void handle(int signal) {
  if (is_interrupt(signal) && deferring.load()) {
    pending.store(signal);  // a GL driver thread may receive it mid-commit: act after it
    return;
  }
  finish(signal);
}

}  // namespace

void remove_temporary(const char* path, Kind kind) {
  if (kind == Kind::file) {
    unlink(path);
    return;
  }
  // getdents64 and unlinkat are plain system calls, safe inside a signal handler, unlike
  // opendir/readdir. The folder is this run's own: every file in it is ours. A worker
  // thread may still add a frame while it is emptied, so it is emptied until rmdir
  // succeeds (a bounded number of times: each worker adds at most one file a frame).
  for (int attempt = 0; kind == Kind::folder && attempt < 64; ++attempt) {
    const int dir = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
      alignas(8) char buffer[4096];
      for (;;) {
        const long bytes = syscall(SYS_getdents64, dir, buffer, sizeof buffer);
        if (bytes <= 0) break;
        for (long at = 0; at < bytes;) {
          struct Entry {
            unsigned long long inode;
            long long offset;
            unsigned short length;
            unsigned char type;
            char name[1];
          };
          const auto* entry = reinterpret_cast<const Entry*>(buffer + at);
          const bool dots =
              entry->name[0] == '.' &&
              (entry->name[1] == '\0' || (entry->name[1] == '.' && entry->name[2] == '\0'));
          if (!dots && entry->type != DT_DIR) unlinkat(dir, entry->name, 0);
          at += entry->length;
        }
      }
      close(dir);
    }
    if (rmdir(path) == 0 || errno != ENOTEMPTY) return;
  }
  rmdir(path);  // fails, harmlessly, on a folder that is not empty
}

void install(const char* program) {
  if (owner != 0) return;
  owner = getpid();
  std::strncpy(program_name, program, sizeof program_name - 1);
  struct sigaction action = {};
  action.sa_handler = handle;
  sigfillset(&action.sa_mask);  // one signal at a time
  for (int s : interrupts) sigaction(s, &action, nullptr);
  for (int s : crashes) sigaction(s, &action, nullptr);
  signal(SIGXFSZ, SIG_IGN);
}

int watch(const std::filesystem::path& path, Kind kind) {
  const std::string& text = path.native();
  if (text.size() >= PATH_MAX) return -1;
  for (int i = 0; i < int(std::size(slots)); ++i) {
    Slot& slot = slots[i];
    if (slot.kind.load() >= 0) continue;
    std::memcpy(slot.path, text.c_str(), text.size() + 1);
    slot.kind.store(int(kind));  // the path is complete before the handler can see it
    return i;
  }
  return -1;
}

void forget(int slot) {
  if (slot >= 0) slots[slot].kind.store(-1);
}

Deferred::Deferred() { deferring.store(true); }

Deferred::~Deferred() {
  deferring.store(false);
  if (const int signal = pending.exchange(0)) finish(signal);
}

}  // namespace hg::signals
