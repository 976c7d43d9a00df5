// about.hpp: a lesson's --about=json, read from the lesson's own program.
#pragma once

#include "io/json.hpp"

#include <cstdio>
#include <filesystem>
#include <string>

namespace gallery {

// `program --about=json` (common/lesson/lesson.cpp writes it): started at once, so that every
// lesson starts up at the same time, and read back by read().
class About {
 public:
  explicit About(const std::filesystem::path& program);
  ~About();
  About(const About&) = delete;
  About& operator=(const About&) = delete;

  hg::json::Value read();

 private:
  std::string command_;
  FILE* pipe_;
};

}  // namespace gallery
