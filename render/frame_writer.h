// FrameWriter: hands finished frames to a writer thread, so the next frame is rendered
// while the last is encoded (ffmpeg) or compressed (PNG). A small bounded queue recycles
// the image buffers; Submit blocks when the writers fall behind. The thread runs at a lower
// priority than the renderers (background_priority.h).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "render/image.h"

namespace vtol::render {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Called on the writer thread, frames in order. Throws Error to stop the run.
  virtual void Write(const Image& frame, int64_t index) = 0;
};

class FrameWriter {
 public:
  FrameWriter(std::vector<FrameSink*> sinks, size_t queue_depth = 2);
  ~FrameWriter();  // stops the thread; frames still queued are dropped
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues *frame (moved out) and leaves a recycled buffer in its place. Rethrows a
  // writer's Error (e.g. ffmpeg died).
  void Submit(Image* frame);
  // Waits until every queued frame is written; rethrows a writer's Error.
  void Drain();

 private:
  void Run();

  std::vector<FrameSink*> sinks_;
  size_t queue_depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Image> queue_;
  std::vector<Image> spare_;
  int64_t next_index_ = 0;
  bool busy_ = false;  // the writer holds a frame
  bool stop_ = false;
  std::exception_ptr failure_;
  std::thread thread_;  // last: starts once everything above exists
};

}  // namespace vtol::render
