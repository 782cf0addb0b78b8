#include "render/frame_farm.h"

#include <utility>

#include "render/error.h"

namespace vtol::render {

FrameFarm::FrameFarm(const RendererConfig& config, int workers, int64_t frame_count, DrawFrame draw)
    : config_(config), workers_(workers), frame_count_(frame_count), draw_(std::move(draw)) {
  if (workers < 1 || workers > 16) {
    throw Error("render threads must be 1..16, got " + std::to_string(workers));
  }
  for (int w = 0; w < workers_; ++w) threads_.emplace_back([this, w] { Work(w); });
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || ready_ == workers_; });
  if (failure_) {
    const std::exception_ptr failure = failure_;
    lock.unlock();
    StopAndJoin();  // a throwing constructor runs no destructor
    std::rethrow_exception(failure);
  }
}

FrameFarm::~FrameFarm() {
  StopAndJoin();
}

void FrameFarm::StopAndJoin() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void FrameFarm::Next(Image* out) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || done_.count(next_) > 0; });
  if (failure_) std::rethrow_exception(failure_);
  auto it = done_.find(next_);
  std::swap(*out, it->second);  // the caller's old image goes back for reuse
  if (!it->second.rgba.empty()) spare_.push_back(std::move(it->second));
  done_.erase(it);
  ++next_;
  lock.unlock();
  changed_.notify_all();
}

void FrameFarm::Work(int worker) {
  try {
    FrameRenderer renderer(config_);  // its GL context is current on this thread only
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (worker == 0) gl_description_ = renderer.gl_description();
      ++ready_;
    }
    changed_.notify_all();
    // At most two frames per worker wait to be handed out: memory stays bounded.
    const int64_t ahead = 2 * static_cast<int64_t>(workers_);
    for (int64_t i = worker; i < frame_count_; i += workers_) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return stop_ || failure_ || i < next_ + ahead; });
        if (stop_ || failure_) return;
      }
      Image frame;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!spare_.empty()) {
          frame = std::move(spare_.back());
          spare_.pop_back();
        }
      }
      draw_(renderer, i, &frame);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done_.emplace(i, std::move(frame));
      }
      changed_.notify_all();
    }
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
    }
    changed_.notify_all();
  }
}

}  // namespace vtol::render
