// memory_sink.hpp: an encoder's file in memory, for bytes that travel before they are
// written (a still's PNG from its encoder process, io/png_process.hpp) and for tests.
#pragma once

#include "base/sink.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace hg {

class MemorySink final : public Sink {
 public:
  explicit MemorySink(std::vector<unsigned char>& bytes) : bytes_(bytes) {}
  size_t write(const void* data, size_t size) override {
    const auto* from = static_cast<const unsigned char*>(data);
    if (bytes_.size() < size_t(position_) + size) bytes_.resize(size_t(position_) + size);
    std::copy(from, from + size, bytes_.begin() + position_);
    position_ += int64_t(size);
    return size;
  }
  bool seek(int64_t position) override {
    if (position < 0) return false;
    position_ = position;
    return true;
  }
  int64_t tell() const override { return position_; }
  int64_t size() const override { return int64_t(bytes_.size()); }

 private:
  std::vector<unsigned char>& bytes_;
  int64_t position_ = 0;
};

}  // namespace hg
