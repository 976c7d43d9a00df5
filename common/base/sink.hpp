// sink.hpp: a file an encoder writes into. The sink checks every write itself, so an
// encoder only asks; a failed write returns less than asked and the sink keeps the reason.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hg {

class Sink {
 public:
  virtual ~Sink() = default;
  // Writes at the position, which moves past what was written; returns how much was.
  virtual size_t write(const void* data, size_t size) = 0;
  virtual bool seek(int64_t position) = 0;  // from the start of the file
  virtual int64_t tell() const = 0;
  virtual int64_t size() const = 0;  // the furthest byte written
};

}  // namespace hg
