// Runs a program and collects its exit code, stdout and stderr (for lesson tests).
#pragma once

#include <fcntl.h>
#include <spawn.h>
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

// argv[0] is the program path. Output goes through files in a fresh temporary folder.
inline Run run(const std::vector<std::string>& argv) {
  char folder[] = "/tmp/homogen-run.XXXXXX";
  if (!mkdtemp(folder)) return {};
  const std::string out_file = std::string(folder) + "/out",
                    err_file = std::string(folder) + "/err";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT, 0600);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  Run result;
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ) == 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  posix_spawn_file_actions_destroy(&actions);
  result.out = slurp(out_file);
  result.err = slurp(err_file);
  std::filesystem::remove_all(folder);
  return result;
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
