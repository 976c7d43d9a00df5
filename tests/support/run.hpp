// Runs a program and collects its exit code, stdout and stderr (for lesson tests).
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace hg::test {

struct Run {
  int exit_code = -1;
  std::string out, err;
  long max_rss_kb = 0;  // the peak resident memory of the program

  // stderr split into lines (without the trailing newline of each).
  std::vector<std::string> err_lines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A program started in the background: its output goes to files in a fresh temporary
// folder; wait() collects its exit code (128 + N for a signal N, as a shell reports it).
class Started {
 public:
  // argv[0] is the program path; `cwd`, if not empty, is the folder it runs in.
  explicit Started(const std::vector<std::string>& argv, const std::string& cwd = "") {
    char folder[] = "/tmp/homogen-run.XXXXXX";
    if (!mkdtemp(folder)) return;
    folder_ = folder;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, (folder_ + "/out").c_str(),
                                     O_WRONLY | O_CREAT, 0600);
    posix_spawn_file_actions_addopen(&actions, 2, (folder_ + "/err").c_str(),
                                     O_WRONLY | O_CREAT, 0600);
    if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ) != 0) pid_ = 0;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~Started() {
    if (pid_ > 0) wait();
  }
  Started(const Started&) = delete;
  Started& operator=(const Started&) = delete;

  pid_t pid() const { return pid_; }
  Run wait() {
    Run result;
    if (pid_ > 0) {
      int status = 0;
      rusage usage{};
      wait4(pid_, &status, 0, &usage);
      result.max_rss_kb = usage.ru_maxrss;
      result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      pid_ = 0;
    }
    if (!folder_.empty()) {
      result.out = slurp(folder_ + "/out");
      result.err = slurp(folder_ + "/err");
      std::filesystem::remove_all(folder_);
      folder_.clear();
    }
    return result;
  }

 private:
  pid_t pid_ = 0;
  std::string folder_;
};

// Runs a program to its end.
inline Run run(const std::vector<std::string>& argv, const std::string& cwd = "") {
  return Started(argv, cwd).wait();
}

// Every file below `dir` with its contents, to see that a failed run changed nothing.
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    files[entry.path().string()] = entry.is_regular_file() ? slurp(entry.path()) : "<dir>";
  return files;
}

// A fresh empty folder under /tmp, removed when the object goes out of scope.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    char name[] = "/tmp/homogen-test.XXXXXX";
    path = mkdtemp(name);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace hg::test
