// The caps on a render's work (docs/RENDER.md, "Limits"): a video of more frames than an hour
// of flight at the highest frame rate, or framebuffers beyond the memory cap, are refused
// (exit 2) before the log's frames are staged or a renderer is built, naming the limit and
// what to change.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "process_helpers.h"
#include "render/error.h"
#include "render/frame_times.h"
#include "render/video.h"
#include "render/work_limits.h"
#include "synthetic_log.h"
#include "test_util.h"

namespace vtol::render {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;

// Whether this is the sanitizer build (scripts/sanitizer_stage.sh). AddressSanitizer reserves
// terabytes of address space for its shadow memory, so no address-space cap can be set on its
// programs, and it adds redzones, a quarantine of freed memory and the shadow itself to their
// resident size.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

struct Outcome {
  int exit_code = -1;
  std::string output;  // stdout and stderr
  double seconds = 0;
};

// `vtolsim ARGS` in `dir`, under `prefix` (a ulimit, say), killed after 30 s: a render
// that would run for hours ends as a failure of this test, not a hung suite.
Outcome Vtolsim(const fs::path& dir, const std::string& args, const std::string& prefix = "") {
  const std::string command = "cd '" + dir.string() + "' && " + prefix + "timeout -s KILL 30 " +
                              VTOLSIM_EXE + " " + args + " 2>&1 </dev/null";
  const auto start = std::chrono::steady_clock::now();
  Outcome o;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[512];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) o.output += buffer;
  const int status = pipe ? ::pclose(pipe) : -1;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

// A log whose last row is at t = last_t_s: the synthetic approach, its last step stretched.
void WriteLogEndingAt(const fs::path& path, double last_t_s) {
  FlightLog log = MakeSyntheticApproach(-3000.0, 0.5);
  log.t_s.back() = last_t_s;
  WriteFlightLogCsv(log, path);
}

TEST(RenderLimits, AVideoOfTooManyFramesIsRefusedBeforeAnyWork) {
  ScratchDir dir;
  // 1e6 s at 30 frames/s is 3e7 frames (hours of rendering); from about 9.3e18 s the frame
  // count overflows an int64_t.
  for (const double last_t_s : {1e6, 1e12, 1e18, 9.3e18, 1e19, 1e300}) {
    WriteLogEndingAt(dir / "log.csv", last_t_s);
    for (const char* output : {"--frames f", "--video v.mp4"}) {
      const std::string args = std::string("render log.csv -q --width 64 --height 36 ") + output;
      const Outcome o = Vtolsim(dir.path(), args);
      EXPECT_EQ(o.exit_code, 2) << last_t_s << " " << args << "\n" << o.output;
      EXPECT_NE(o.output.find("frames"), std::string::npos) << o.output;
      EXPECT_NE(o.output.find("at most 864000"), std::string::npos) << o.output;
      EXPECT_NE(o.output.find("--fps"), std::string::npos) << o.output;  // what to change
      EXPECT_NE(o.output.find("--start-x"), std::string::npos) << o.output;
      EXPECT_LT(o.seconds, 10.0) << args;
      EXPECT_FALSE(fs::exists(dir / "f")) << args;
      EXPECT_FALSE(fs::exists(dir / "v.mp4")) << args;
    }
  }
  // At the cap itself (an hour at 240 frames/s) the schedule is accepted: the refusal of a
  // missing asset comes later, from the renderer, before any frame.
  WriteLogEndingAt(dir / "log.csv", 3600.0);
  const Outcome at_cap = Vtolsim(dir.path(),
                                 "render log.csv -q --width 64 --height 36 --fps 240 --video "
                                 "v.mp4 --assets /nonexistent");
  EXPECT_EQ(at_cap.exit_code, 2) << at_cap.output;
  EXPECT_EQ(at_cap.output.find("at most 864000"), std::string::npos) << at_cap.output;
  EXPECT_NE(at_cap.output.find("helicopter"), std::string::npos) << at_cap.output;
}

TEST(RenderLimits, FramebuffersBeyondTheMemoryCapAreRefusedBeforeAnyRenderer) {
  ScratchDir dir;
  WriteLogEndingAt(dir / "log.csv", 120.0);
  // 8192x8192 with 4 samples on 16 renderers once took 10.8 GB and then failed with
  // "framebuffer is incomplete". The memory is capped here (8 GiB) so that a regression
  // fails this test instead of taking the machine's: the address space, or under
  // AddressSanitizer (which cannot run under that cap) what its allocator hands out.
  const std::string cap_memory = kAddressSanitizer
                                     ? "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:malloc_limit_mb=8192\" "
                                     : "ulimit -v 8388608 && ";
  const Outcome o =
      Vtolsim(dir.path(),
              "render log.csv -q --frames f --width 8192 --height 8192 --samples 4 --threads 16",
              cap_memory);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("memory"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("4 GiB"), std::string::npos) << o.output;
  for (const char* what : {"--width", "--height", "--samples", "--threads"}) {
    EXPECT_NE(o.output.find(what), std::string::npos) << what << ": " << o.output;
  }
  EXPECT_LT(o.seconds, 10.0);
  EXPECT_FALSE(fs::exists(dir / "f"));
}

TEST(RenderLimits, TheFrameCapIsCountedBeforeTheCountCanOverflow) {
  FlightLog log = MakeSyntheticApproach(-3000.0, 0.5);
  log.t_s.back() = 3600.0;
  EXPECT_EQ(ScheduleFrames(log, 240.0, {}, {}).frame_count, kMaxFrames);
  EXPECT_THROW(ScheduleFrames(log, 240.01, {}, {}), Error);
  log.t_s.back() = 1e19;  // 3e20 frames at 30 frames/s: beyond int64_t
  try {
    ScheduleFrames(log, 30.0, {}, {});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("3e+20 frames (1e+19 s of flight at 30 frames/s)"),
              std::string::npos)
        << e.what();
  }
  // A part of the flight is within the cap.
  EXPECT_GT(ScheduleFrames(log, 30.0, {}, -3200.0).frame_count, 0);
}

TEST(RenderLimits, TheMemoryEstimateGrowsWithPixelsSamplesAndThreads) {
  constexpr uint64_t kGiB = uint64_t{1} << 30;
  const VideoOptions defaults;
  const uint64_t nominal = RenderMemoryBytes(defaults.width_px, defaults.height_px,
                                             defaults.samples, defaults.render_threads);
  EXPECT_LT(nominal, kGiB / 2);
  EXPECT_NO_THROW(CheckRenderMemory(defaults));
  EXPECT_LT(RenderMemoryBytes(3840, 2160, 4, 2), 2 * kGiB);  // 4K with MSAA fits
  EXPECT_LT(RenderMemoryBytes(8192, 8192, 1, 1), kMaxRenderMemoryBytes);
  EXPECT_GT(RenderMemoryBytes(8192, 8192, 1, 2), kMaxRenderMemoryBytes);
  EXPECT_GT(RenderMemoryBytes(8192, 8192, 4, 16), 12 * kMaxRenderMemoryBytes);  // the 10.8 GB case
  EXPECT_GT(RenderMemoryBytes(1280, 720, 4, 2), nominal);
  EXPECT_GT(RenderMemoryBytes(1280, 720, 1, 3), nominal);
  // Sizes beyond every option's range are too much, not a product that wrapped around.
  EXPECT_EQ(RenderMemoryBytes(INT32_MAX, INT32_MAX, 4, INT32_MAX), UINT64_MAX);
  EXPECT_GT(RenderMemoryBytes(INT32_MAX, INT32_MAX, 4, 1), kMaxRenderMemoryBytes);
  VideoOptions big;
  big.width_px = big.height_px = 8192;
  big.render_threads = 2;
  EXPECT_THROW(CheckRenderMemory(big), Error);
  EXPECT_THROW(CheckVideoOptions(big), Error);  // RenderVideo's checks include it
}

// The peak memory of `vtolsim render` with these settings, frames only (no ffmpeg, whose
// memory wait4 would count as the render's), in bytes.
uint64_t PeakBytes(const fs::path& dir, const std::string& size, const std::string& samples,
                   const std::string& threads) {
  const pid_t pid = testing_support::Start(
      VTOLSIM_EXE,
      {"render", "log.csv", "-q", "--width", size, "--height", size, "--samples", samples,
       "--threads", threads, "--end-x", "-3490", "--frames", "f" + samples + threads},
      dir);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  return static_cast<uint64_t>(usage.ru_maxrss) * 1024;  // kB
}

TEST(RenderLimits, TheMemoryEstimateBoundsWhatARenderTakes) {
  if (kAddressSanitizer) {
    GTEST_SKIP() << "AddressSanitizer's shadow memory, redzones and quarantine are in the "
                    "resident size: the estimate is of the renderer's own memory";
  }
  ScratchDir dir;
  WriteLogEndingAt(dir / "log.csv", 120.0);
  // 12 frames of 768x768, enough to fill the queues: the estimate is above what was taken
  // (by about 15 %), and not so far above that the cap would refuse renders that fit.
  for (const auto& [samples, threads] : {std::pair<int, int>{1, 1}, {4, 2}, {1, 3}}) {
    const uint64_t peak =
        PeakBytes(dir.path(), "768", std::to_string(samples), std::to_string(threads));
    const uint64_t estimate = RenderMemoryBytes(768, 768, samples, threads);
    EXPECT_LE(peak, estimate) << samples << " samples, " << threads << " threads";
    EXPECT_GT(static_cast<double>(peak), 0.7 * static_cast<double>(estimate))
        << samples << " samples, " << threads << " threads";
  }
}

}  // namespace
}  // namespace vtol::render
