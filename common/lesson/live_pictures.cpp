// live_pictures.cpp: a live window's pictures, drawn on a thread of their own.
#include "lesson/live_pictures.hpp"

#include "base/error.hpp"
#include "draw/renderer.hpp"
#include "gl/context.hpp"
#include "gl/offscreen.hpp"
#include "lesson/live_window.hpp"  // window_pixels

#include <chrono>
#include <future>

namespace hg {

LivePictures::LivePictures(const LessonInfo& info, const CommonOptions& given,
                           const std::function<void(Frame&)>& draw, std::function<void()> done)
    : info_(info), given_(given), lesson_draw_(draw), done_(std::move(done)) {
  std::promise<void> started;
  std::future<void> ready = started.get_future();
  thread_ = std::thread([this, &started] { run(&started); });
  try {
    ready.get();  // the context's failure, rethrown here
  } catch (...) {
    thread_.join();
    throw;
  }
}

LivePictures::~LivePictures() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

bool LivePictures::busy() {
  std::lock_guard<std::mutex> lock(mutex_);
  return job_ || drawing_;
}

void LivePictures::draw(Job job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = std::move(job);
  }
  changed_.notify_all();
}

void LivePictures::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !job_ && !drawing_; });
}

std::optional<LivePictures::Result> LivePictures::take() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<Result> result = std::move(result_);
  result_.reset();
  return result;
}

void LivePictures::run(std::promise<void>* started) {
  std::optional<GLContext> context;
  std::optional<Renderer> renderer;
  int samples = 0;
  try {
    context.emplace(given_.backend, given_.device);
    samples = given_.samples_given ? given_.samples : std::min(given_.samples, max_samples());
    renderer.emplace();
    started->set_value();
  } catch (...) {
    started->set_exception(std::current_exception());
    return;
  }
  std::optional<Offscreen> target;
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return quit_ || job_; });
      if (quit_) break;
      job = std::move(*job_);
      job_.reset();
      drawing_ = true;
    }
    Result result;
    const auto start = std::chrono::steady_clock::now();
    try {
      const int w = job.options.width, h = job.options.height;
      if (!target || target->width() != w || target->height() != h)
        target.emplace(w, h, samples);
      result.image = draw_picture(info_, job.options, 0, job.options.progress.has_value(),
                                  *renderer, *target, lesson_draw_, job.panel, false)
                         .image;
      window_pixels(result.image, result.bgra);  // here, beside the window's thread
    } catch (const std::exception& failed) {
      result.error = one_line(failed.what());
    }
    result.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = std::move(result);
      done_();  // before wait() returns: the window it wakes may be closed after that
      drawing_ = false;
    }
    changed_.notify_all();
  }
  target.reset();  // GL objects before their context
  renderer.reset();
}

}  // namespace hg
