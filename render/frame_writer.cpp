#include "render/frame_writer.h"

#include <utility>

#include "render/background_priority.h"

namespace vtol::render {

FrameWriter::FrameWriter(std::vector<FrameSink*> sinks, size_t queue_depth)
    : sinks_(std::move(sinks)), queue_depth_(queue_depth), thread_([this] { Run(); }) {}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void FrameWriter::Submit(Image* frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || queue_.size() < queue_depth_; });
  if (failure_) std::rethrow_exception(failure_);
  queue_.push_back(std::move(*frame));
  if (!spare_.empty()) {
    *frame = std::move(spare_.back());
    spare_.pop_back();
  } else {
    *frame = Image{};
  }
  lock.unlock();
  changed_.notify_all();
}

void FrameWriter::Drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return failure_ || (queue_.empty() && !busy_); });
  if (failure_) std::rethrow_exception(failure_);
}

void FrameWriter::Run() {
  RunInBackground();  // behind the renderers: the queue lets it fall behind a little
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (stop_ || failure_) return;
    Image frame = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    const int64_t index = next_index_++;
    lock.unlock();
    changed_.notify_all();
    std::exception_ptr failure;
    try {
      for (FrameSink* sink : sinks_) sink->Write(frame, index);
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    spare_.push_back(std::move(frame));
    if (failure) failure_ = failure;
    changed_.notify_all();
    if (failure_) return;
  }
}

}  // namespace vtol::render
