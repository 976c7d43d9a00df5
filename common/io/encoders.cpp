// encoders.cpp: the encoder module opened on a thread of its own, once.
#include "io/encoders.hpp"

#include "base/error.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <future>
#include <mutex>
#include <string>
#include <thread>

namespace hg {

namespace {

constexpr const char* entry_point = "homogen_encoders";

struct Loaded {
  const Encoders* encoders = nullptr;
  std::string error;  // why not, when encoders is null
};

Loaded load() {
  const std::string path = encoder_file("homogen-encoders.so").string();
  // The module is never closed: its encoders live as long as the program.
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!module) return {nullptr, one_line("the encoder module: " + std::string(dlerror()))};
  using Entry = const Encoders*();
  auto* entry = reinterpret_cast<Entry*>(dlsym(module, entry_point));
  if (!entry) return {nullptr, "the encoder module " + path + " has no " + entry_point};
  return {entry(), {}};
}

// The thread that opens the module, joined once it has: a thread still ending at exit
// races LeakSanitizer's stop of the world (its tracer crashed so once, at the end of
// an animation under the asan preset).
struct Loader {
  std::promise<Loaded> promise;
  std::shared_future<Loaded> result = promise.get_future().share();
  std::thread thread;
  std::once_flag joined;
  ~Loader() {  // a run that ends before its first encode: wait for the dlopen to finish
    if (thread.joinable()) thread.join();
  }
};
Loader& loader() {
  static Loader instance;
  return instance;
}
std::once_flag started;

}  // namespace

std::filesystem::path encoder_file(std::string_view name) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path folder = error ? std::filesystem::path(".") : self.parent_path();
  return (folder / ".." / "lib" / "homogen" / name).lexically_normal();
}

void preload_encoders() {
  std::call_once(started, [] {
    Loader& l = loader();
    l.thread = std::thread([&l] { l.promise.set_value(load()); });
  });
}

const Encoders& encoders() {
  preload_encoders();
  Loader& l = loader();
  std::call_once(l.joined, [&l] { l.thread.join(); });
  const Loaded& loaded = l.result.get();
  if (!loaded.encoders) throw ResourceError(loaded.error);
  return *loaded.encoders;
}

}  // namespace hg
