#include "render/progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace vtol::render {
namespace {

std::string MinutesSeconds(double seconds) {
  const auto s = static_cast<int64_t>(std::max(0.0, std::round(seconds)));
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

}  // namespace

Progress::Progress(std::ostream* out, int64_t total_frames, bool interactive, std::string label)
    : out_(out),
      total_(total_frames),
      interactive_(interactive),
      label_(std::move(label)),
      start_(Clock::now()),
      last_report_(start_) {}

std::string Progress::Format(int64_t done, int64_t total, double elapsed_s, bool bar) {
  const double fps = elapsed_s > 0.0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double eta_s = fps > 0.0 ? static_cast<double>(total - done) / fps : 0.0;
  std::string text;
  if (bar) {
    constexpr int kWidth = 30;
    const int filled = total > 0 ? static_cast<int>(kWidth * done / total) : kWidth;
    // Appended piecewise: GCC 12 misreports "literal" + std::string under -Wrestrict.
    text.push_back('[');
    text.append(static_cast<size_t>(filled), '#');
    text.append(static_cast<size_t>(kWidth - filled), '.');
    text.append("] ");
  }
  return text +
         fmt::format("{}/{} frames  {:.1f} fps  ETA {}", done, total, fps, MinutesSeconds(eta_s));
}

void Progress::Update(int64_t frames_done) {
  const Clock::time_point now = Clock::now();
  const auto period = interactive_ ? std::chrono::milliseconds(200) : std::chrono::seconds(5);
  if (now - last_report_ < period) return;
  last_report_ = now;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  if (interactive_) {
    *out_ << "\r" << label_ << Format(frames_done, total_, elapsed_s, true) << "   " << std::flush;
  } else {
    *out_ << label_ << Format(frames_done, total_, elapsed_s, false) << "\n" << std::flush;
  }
}

void Progress::Finish() {
  if (interactive_) *out_ << "\r\x1b[K" << std::flush;  // clear the bar
}

}  // namespace vtol::render
