// live_pictures.hpp: a live window's pictures, drawn by draw_picture() on a thread of
// their own in the lesson's GL context, while the window shows the last one: playing,
// picture N+1 is drawn as picture N is presented.
#pragma once

#include "base/image.hpp"
#include "lesson/lesson.hpp"

#include <condition_variable>
#include <exception>
#include <functional>
#include <future>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace hg {

class LivePictures {
 public:
  struct Job {
    CommonOptions options;  // its size, --progress, --lang, --plain as drawn
    bool panel = true;      // false: a prediction's picture, the panel hidden
  };
  struct Result {
    Image image;                      // empty if it failed
    std::vector<unsigned char> bgra;  // the same as the window shows it (window_pixels)
    std::string error;                // why, one line
    double ms = 0;                    // how long it took
  };

  // Makes the lesson's context (given.backend, given.device) on the thread: its failure
  // is thrown here, the same exit 5 as a still's. `done` is called on the thread when a
  // picture is ready (glfwPostEmptyEvent, so that the window wakes).
  LivePictures(const LessonInfo& info, const CommonOptions& given,
               const std::function<void(Frame&)>& draw, std::function<void()> done);
  ~LivePictures();  // the picture in flight finished, the context ended on its thread
  LivePictures(const LivePictures&) = delete;
  LivePictures& operator=(const LivePictures&) = delete;

  // Whether a picture is being drawn: then the lesson's options are being read, so that
  // nothing may change them (wait() first).
  bool busy();
  void draw(Job job);            // starts a picture; not while busy
  void wait();                   // until the picture in flight is done
  std::optional<Result> take();  // the finished picture, once

 private:
  void run(std::promise<void>* started);

  const LessonInfo& info_;
  const CommonOptions given_;
  const std::function<void(Frame&)>& lesson_draw_;
  std::function<void()> done_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Job> job_;        // to draw
  bool drawing_ = false;          // job_ taken, not yet in result_
  std::optional<Result> result_;  // drawn, not yet taken
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace hg
