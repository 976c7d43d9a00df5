// png_process_wire.hpp: what the lesson and homogen-png say to each other
// (png_process.hpp), on a stream socket that is homogen-png's descriptor 3.
//
//   request: 'P', int32 width, int32 height, then width × height × 3 bytes (an Image)
//   answer:  '+' and the PNG, or '-' and the encoder's reason, each after a uint64 length
//
// Private to io/: png_process.cpp and png_process_main.cpp.
#pragma once

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>

namespace hg::png_wire {

constexpr int descriptor = 3;                      // homogen-png's end of the socket
constexpr int64_t most_pixels = int64_t(1) << 28;  // a sanity bound on a request's size

// The whole of `size` bytes, or false at an error or the end of the stream.
inline bool receive(int fd, void* data, size_t size) {
  auto* at = static_cast<unsigned char*>(data);
  while (size > 0) {
    const ssize_t n = recv(fd, at, size, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += n, size -= size_t(n);
  }
  return true;
}

// The whole of `size` bytes, or false at an error (a peer gone is EPIPE, not SIGPIPE).
inline bool send_all(int fd, const void* data, size_t size) {
  const auto* at = static_cast<const unsigned char*>(data);
  while (size > 0) {
    const ssize_t n = send(fd, at, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += n, size -= size_t(n);
  }
  return true;
}

}  // namespace hg::png_wire
