#include "encoders.hpp"

#include "error.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <future>
#include <mutex>
#include <string>

namespace hg {

namespace {

constexpr const char* entry_point = "homogen_encoders";

struct Loaded {
  const Encoders* encoders = nullptr;
  std::string error;  // why not, when encoders is null
};

// ../lib/homogen/homogen-encoders.so from the folder of the running program.
std::filesystem::path module_path() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path folder = error ? std::filesystem::path(".") : self.parent_path();
  return (folder / ".." / "lib" / "homogen" / "homogen-encoders.so").lexically_normal();
}

Loaded load() {
  const std::string path = module_path().string();
  // The module is never closed: its encoders live as long as the program.
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!module) return {nullptr, one_line("the encoder module: " + std::string(dlerror()))};
  using Entry = const Encoders*();
  auto* entry = reinterpret_cast<Entry*>(dlsym(module, entry_point));
  if (!entry) return {nullptr, "the encoder module " + path + " has no " + entry_point};
  return {entry(), {}};
}

std::once_flag started;
std::shared_future<Loaded> loading;

}  // namespace

void preload_encoders() {
  std::call_once(started, [] { loading = std::async(std::launch::async, load).share(); });
}

const Encoders& encoders() {
  preload_encoders();
  const Loaded& loaded = loading.get();
  if (!loaded.encoders) throw ResourceError(loaded.error);
  return *loaded.encoders;
}

}  // namespace hg
