// What an interrupted or crashed run leaves behind: nothing but one line on stderr.
//
// A lesson writes its outputs under temporary names (output.hpp). If the run is
// interrupted (SIGINT, SIGTERM, SIGHUP, SIGQUIT) or crashes (SIGSEGV, SIGBUS, SIGFPE,
// SIGILL, SIGABRT, e.g. inside a GL driver), the handler removes every temporary it was
// told about, says one line "NN_name: interrupted by SIGINT; no output was changed",
// and lets the signal end the process as it would have (the shell reports 128 + the
// signal number: 130 for SIGINT, 143 for SIGTERM, 139 for SIGSEGV). The handler uses
// async-signal-safe calls only. SIGKILL cannot be caught: what it leaves is documented
// in the README ("Errors and exit codes").
#pragma once

#include <filesystem>

namespace hg::signals {

// Installs the handlers, once per process; `program` starts the line the handler says.
// SIGXFSZ is ignored, so a write over `ulimit -f` fails with EFBIG and is reported.
void install(const char* program);

// A temporary the handler removes: a file, or a folder whose files are all this run's
// (removed with them). A watched folder made for the outputs (the default out/) is
// removed only if it is empty. Returns the slot to forget(); at most 16 at once.
enum class Kind { file, folder, made_folder };
int watch(const std::filesystem::path& path, Kind kind);
void forget(int slot);

// While one exists, SIGINT, SIGTERM, SIGHUP and SIGQUIT wait until it ends: outputs are
// renamed into place as one step that an interrupt cannot split.
class Deferred {
 public:
  Deferred();
  ~Deferred();
  Deferred(const Deferred&) = delete;
  Deferred& operator=(const Deferred&) = delete;
};

// Removes a temporary as the handler would (async-signal-safe; also used on failure).
void remove_temporary(const char* path, Kind kind);

}  // namespace hg::signals
