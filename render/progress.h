// Progress: frames done, frames per second and time left, on a stream (stderr). On a
// terminal a bar redrawn in place a few times a second; otherwise (CI logs, pipes) one
// line every few seconds, so logs stay short.
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace vtol::render {

class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  Progress(std::ostream* out, int64_t total_frames, bool interactive, std::string label);
  void Update(int64_t frames_done);  // cheap when nothing is due
  // Ends the reports: clears the bar on a terminal. The totals are the caller's to print,
  // once (RenderStats; `vtolsim render` prints them with the GL used).
  void Finish();

  // The text of one report (exposed for tests): "[####....] 12/300 frames  31.2 fps  ETA 0:09".
  static std::string Format(int64_t done, int64_t total, double elapsed_s, bool bar);

 private:
  std::ostream* out_;
  int64_t total_;
  bool interactive_;
  std::string label_;
  Clock::time_point start_;
  Clock::time_point last_report_;
};

}  // namespace vtol::render
