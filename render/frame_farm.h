// FrameFarm: renders a video's frames on several threads, each with its own FrameRenderer
// (and so its own OSMesa context), and hands them out in order. One llvmpipe frame keeps
// little more than one core busy (the render thread's vertex work and the rasterizer
// threads wait on each other at the read-back), so two renderers on alternate frames fill
// a 2-core machine: llvmpipe rasterizes their scenes in turn (one rasterizer per process),
// while the other renderer transforms, bins, reads back or smooths. Frames do not depend
// on which renderer drew them.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/frame_renderer.h"
#include "render/image.h"

namespace vtol::render {

class FrameFarm {
 public:
  // Draws frame `index` with `renderer` into *out; called on the worker threads.
  using DrawFrame = std::function<void(FrameRenderer& renderer, int64_t index, Image* out)>;

  // Starts `workers` threads and waits until each has built its renderer; rethrows the
  // first renderer's Error (a missing asset, say) before any frame is drawn.
  FrameFarm(const RendererConfig& config, int workers, int64_t frame_count, DrawFrame draw);
  ~FrameFarm();  // stops the workers and joins them
  FrameFarm(const FrameFarm&) = delete;
  FrameFarm& operator=(const FrameFarm&) = delete;

  // Moves the next frame, in index order, into *out; rethrows a worker's Error.
  void Next(Image* out);

  const std::string& gl_description() const { return gl_description_; }

 private:
  void Work(int worker);
  void StopAndJoin();

  RendererConfig config_;
  int workers_;
  int64_t frame_count_;
  DrawFrame draw_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<int64_t, Image> done_;  // rendered, not yet handed out
  std::vector<Image> spare_;       // handed back by Next: reused, not reallocated
  int64_t next_ = 0;               // the index Next hands out next
  int ready_ = 0;                  // workers whose renderer is built
  bool stop_ = false;
  std::exception_ptr failure_;
  std::string gl_description_;
  std::vector<std::thread> threads_;  // last: started once the rest exists
};

}  // namespace vtol::render
