// frame_writer.cpp: an animation's frames encoded on worker threads while the next is drawn.
#include "io/frame_writer.hpp"

#include <signal.h>

#include <algorithm>

namespace hg {

namespace {

// Interrupts go to the GL thread, whose handler removes the temporaries (signals.hpp);
// a crash is still reported from the thread where it happens.
void leave_interrupts_to_the_main_thread() {
  sigset_t interrupts;
  sigemptyset(&interrupts);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&interrupts, s);
  pthread_sigmask(SIG_BLOCK, &interrupts, nullptr);
}

}  // namespace

int FrameWriter::default_workers() {
  return std::clamp(int(std::thread::hardware_concurrency()), 1, 4);
}

FrameWriter::FrameWriter(Outputs& outputs, std::vector<Outputs::Animation*> animations,
                         int workers, int in_flight)
    : outputs_(outputs),
      animations_(std::move(animations)),
      in_flight_(size_t(std::max(in_flight, 1))),
      frames_(animations_.size()) {
  for (size_t a = 0; a < animations_.size(); ++a)
    threads_.emplace_back(&FrameWriter::encode_animation, this, a);
  for (int k = 0; k < std::max(workers, 1); ++k)
    threads_.emplace_back(&FrameWriter::encode_pngs, this);
}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    if (!error_) error_ = std::make_exception_ptr(std::runtime_error("stopped"));
    pngs_.clear();
    for (auto& queue : frames_) queue.clear();
  }
  changed_.notify_all();
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

void FrameWriter::rethrow() {
  if (error_) std::rethrow_exception(error_);
}

void FrameWriter::add(int index, Image image) {
  auto shared = std::make_shared<const Image>(std::move(image));
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] {
    return error_ || (pngs_.size() < in_flight_ &&
                      std::all_of(frames_.begin(), frames_.end(), [this](const auto& queue) {
                        return queue.size() < in_flight_;
                      }));
  });
  rethrow();
  pngs_.push_back({index, shared});
  for (auto& queue : frames_) queue.push_back({index, shared});
  changed_.notify_all();
}

void FrameWriter::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : threads_) t.join();
  rethrow();
}

void FrameWriter::failed(std::exception_ptr error) {
  std::lock_guard lock(mutex_);
  if (!error_) error_ = error;
  pngs_.clear();
  for (auto& queue : frames_) queue.clear();
  changed_.notify_all();
}

std::optional<FrameWriter::Job> FrameWriter::next(std::deque<Job>& queue) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return error_ || closing_ || !queue.empty(); });
  if (error_ || queue.empty()) return std::nullopt;  // failed, or closing with all done
  Job job = std::move(queue.front());
  queue.pop_front();
  changed_.notify_all();
  return job;
}

void FrameWriter::encode_pngs() {
  leave_interrupts_to_the_main_thread();
  try {
    while (const std::optional<Job> job = next(pngs_))
      outputs_.write_frame(job->index, *job->image);
  } catch (...) {
    failed(std::current_exception());
  }
}

void FrameWriter::encode_animation(size_t which) {
  leave_interrupts_to_the_main_thread();
  try {
    Outputs::Animation& animation = *animations_[which];
    while (const std::optional<Job> job = next(frames_[which])) animation.add(*job->image);
    {
      std::lock_guard lock(mutex_);
      if (error_) return;  // no trailer on a failed run: the file is discarded
    }
    animation.close();
  } catch (...) {
    failed(std::current_exception());
  }
}

}  // namespace hg
