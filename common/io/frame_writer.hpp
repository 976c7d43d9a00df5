// frame_writer.hpp: an animation's frames written while the GL thread draws the next.
//
// The GL thread renders, reads back and captions frame k, then hands the image over.
// Each frame's PNG is encoded on one of `workers` threads; each animation (GIF, MP4),
// whose frames depend on the frames before, on one thread of its own, in frame order. At most `in_flight`
// frames wait at once, so memory stays flat however long the animation. The files do
// not depend on the number of workers (the MP4's bytes, see video.hpp, nearly always).
#pragma once

#include "io/output.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace hg {

class FrameWriter {
 public:
  // The workers a machine gets: its cores, at most 4 (PNG encoding stops gaining there).
  static int default_workers();

  FrameWriter(Outputs& outputs, std::vector<Outputs::Animation*> animations, int workers,
              int in_flight = 8);
  ~FrameWriter();  // without finish(): stops the workers, drops what waits
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Frame `index` (0, 1, 2, ... in order). Waits while `in_flight` frames are queued;
  // throws what a worker threw, if one failed.
  void add(int index, Image image);
  // Waits for every frame to be written and the animations closed; throws a worker's error.
  void finish();

 private:
  struct Job {
    int index;
    std::shared_ptr<const Image> image;
  };
  // The next frame of `queue`; none once a thread failed, or when closing and all taken.
  std::optional<Job> next(std::deque<Job>& queue);
  void encode_pngs();
  void encode_animation(size_t which);
  void failed(std::exception_ptr error);
  void rethrow();  // with mutex_ held

  Outputs& outputs_;
  std::vector<Outputs::Animation*> animations_;
  const size_t in_flight_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> pngs_;                 // waiting for a PNG worker
  std::vector<std::deque<Job>> frames_;  // waiting for each animation's thread
  bool closing_ = false;                 // no more frames will come
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace hg
