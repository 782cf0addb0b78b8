#include "render/video.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "base/executables.h"
#include "base/temporaries.h"
#include "render/frame_farm.h"
#include "render/frame_times.h"
#include "render/frame_writer.h"
#include "render/png_sequence.h"
#include "render/progress.h"
#include "render/strip_chart.h"
#include "render/video_encoder.h"
#include "render/work_limits.h"

namespace vtol::render {

void CheckVideoOptions(const VideoOptions& o) {
  if (o.video_path.empty() && o.frames_dir.empty()) {
    throw Error("nothing to write: give a video file, a frames directory, or both");
  }
  if (!(o.fps > 0.0 && o.fps <= 240.0))
    throw Error(fmt::format("fps must be in (0, 240], got {}", o.fps));
  CheckSegment(o.segment);
  if (!o.video_path.empty() && (o.width_px % 2 != 0 || o.height_px % 2 != 0)) {
    throw Error(fmt::format("H.264 video needs an even width and height, got {}x{}", o.width_px,
                            o.height_px));
  }
  CheckRenderMemory(o);
}

RenderStats RenderVideo(const std::filesystem::path& log_csv_or_run_dir,
                        const VideoOptions& options) {
  CheckVideoOptions(options);
  return RenderVideo(ReadFlightLog(log_csv_or_run_dir), options);
}

RenderStats RenderVideo(const FlightLog& log, const VideoOptions& options) {
  return RenderVideo(log, options, nullptr);
}

RenderStats RenderVideo(const FlightLog& log, const VideoOptions& options, const GhostRun* ghost) {
  // Everything that can be checked is checked before the first frame.
  CheckVideoOptions(options);
  ValidateFlightLog(log);
  if (ghost != nullptr) {
    ValidateFlightLog(ghost->log);
    CheckSharedClock(log, ghost->log);
  }
  std::optional<std::filesystem::path> ffmpeg;
  if (!options.video_path.empty()) {
    ffmpeg = base::FindExecutable(options.ffmpeg);
    if (!ffmpeg) {
      throw Error("ffmpeg not found ('" + options.ffmpeg +
                  "' is not an executable on PATH); install the ffmpeg package, or write "
                  "frames only with --frames");
    }
  }
  const FrameSchedule schedule = ScheduleFrames(log, options.fps, options.segment);
  RendererConfig config;
  config.width_px = options.width_px;
  config.height_px = options.height_px;
  config.samples = options.samples;
  config.asset_dir = options.asset_dir;
  config.font_file = options.font_file;
  config.overlay = options.overlay;
  config.rotor_rev_per_s = options.rotor_rev_per_s;
  const StripChart chart(log);
  // Renderers first: a missing asset fails before any output or ffmpeg exists.
  FrameFarm farm(config, options.render_threads, schedule.frame_count,
                 [&](FrameRenderer& renderer, int64_t i, Image* out) {
                   const double t_s = schedule.TimeOf(i);
                   if (ghost == nullptr) {
                     renderer.Render(SampleAt(log, t_s), options.camera, &chart, out);
                     return;
                   }
                   // A shared clock: both runs at t_s; past its last row the ghost rests
                   // where that row puts it (SampleAt clamps).
                   const Ghost g{SampleAt(ghost->log, t_s), ghost->solid_label, ghost->ghost_label};
                   renderer.Render(SampleAt(log, t_s), options.camera, &chart, out, &g);
                 });

  std::unique_ptr<VideoEncoder> encoder;
  std::unique_ptr<PngSequence> pngs;
  std::vector<FrameSink*> sinks;
  if (!options.frames_dir.empty()) {  // before ffmpeg starts: nothing to stop if this fails
    base::MakeDirectories(options.frames_dir);
    pngs = std::make_unique<PngSequence>(options.frames_dir);
    sinks.push_back(pngs.get());
  }
  if (!options.video_path.empty()) {
    EncoderOptions encoder_options;
    encoder_options.ffmpeg = *ffmpeg;
    encoder_options.width_px = options.width_px;
    encoder_options.height_px = options.height_px;
    encoder_options.fps = options.fps;
    encoder_options.crf = options.crf;
    encoder_options.preset = options.preset;
    encoder = std::make_unique<VideoEncoder>(encoder_options, options.video_path);
    sinks.push_back(encoder.get());
  }

  const auto start = std::chrono::steady_clock::now();
  Progress progress(&std::cerr, schedule.frame_count, ::isatty(STDERR_FILENO) == 1, "render: ");
  {
    FrameWriter writer(sinks);
    Image frame;
    for (int64_t i = 0; i < schedule.frame_count; ++i) {
      farm.Next(&frame);
      writer.Submit(&frame);
      if (options.progress) progress.Update(i + 1);
    }
    writer.Drain();
  }
  if (encoder) encoder->Finish();

  RenderStats stats;
  stats.frames = schedule.frame_count;
  stats.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats.fps = static_cast<double>(stats.frames) / std::max(stats.wall_s, 1e-9);
  stats.gl = farm.gl_description();
  if (options.progress) progress.Finish();
  return stats;
}

}  // namespace vtol::render
