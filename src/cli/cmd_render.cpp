// `vtolsim render RUN_DIR_OR_LOG`: the approach video (and/or PNG frames) of a logged run.
#include <fmt/format.h>

#include <optional>
#include <string>

#include "base/excerpt.h"
#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "render/frame_times.h"
#include "render/png_sequence.h"
#include "render/video.h"

namespace vtol::cli {
namespace {

// The command's options go straight into VideoOptions, whose defaults are the command's.
struct RenderArgs {
  std::string log;
  std::string camera = render::CameraName(render::VideoOptions{}.camera);
  bool no_overlay = false;
  bool quiet = false;
  std::string staged_video;  // `vtolsim run --video`: write exactly here, the caller commits
  render::VideoOptions video;
  OutputOptions output;
};

std::string CameraList() {
  return fmt::format("{}", fmt::join(render::CameraNames(), ", "));
}

int RunRender(const RenderArgs& args) {
  const std::optional<render::CameraKind> camera = render::ParseCameraKind(args.camera);
  if (!camera) {
    throw InputError(
        fmt::format("unknown camera {} ({})", base::QuotedExcerpt(args.camera), CameraList()));
  }
  render::VideoOptions options = args.video;
  options.camera = *camera;
  options.overlay = !args.no_overlay;
  options.progress = !args.quiet;
  // Both outputs are checked before the first frame, and written under temporary names.
  std::optional<base::FileOutput> video;
  std::optional<base::OutputSet> frames;
  if (!args.staged_video.empty()) {
    options.video_path = args.staged_video;
  } else if (!args.video.video_path.empty()) {
    video.emplace(args.video.video_path, args.output.policy());
    options.video_path = video->temp_path();
  }
  render::RenderStats stats;
  try {
    // What the options alone decide (the memory of the frames) before the log is read.
    render::CheckVideoOptions(options);
    const render::FlightLog log = render::ReadFlightLog(args.log);
    if (!args.video.frames_dir.empty()) {
      frames.emplace(args.video.frames_dir, "render --frames", base::Placement::kOwnDirectory,
                     args.output.policy());
      options.frames_dir = frames->staging();
      // Each frame's file checked now, not after a render of minutes; the schedule refuses
      // more frames than a video may have before any is staged.
      const int64_t count =
          render::ScheduleFrames(log, options.fps, options.start_x_m, options.end_x_m).frame_count;
      for (int64_t i = 0; i < count; ++i) frames->Stage(render::PngSequence::FileName(i));
    }
    stats = render::RenderVideo(log, options);
  } catch (const render::Error& e) {
    throw InputError(e.what());
  }
  if (video && frames) frames->CheckStaged();  // both checked before either is put in place
  if (video) video->Commit();
  if (frames) frames->Commit();
  if (!args.quiet) {
    // The one line of totals: the renderer's progress ends without one (render/progress.h).
    fmt::print(stderr, "vtolsim render: {} frames in {:.1f} s ({:.1f} fps; {})\n", stats.frames,
               stats.wall_s, stats.fps, stats.gl);
  }
  return kExitOk;
}

}  // namespace

void AddRenderCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RenderArgs>();
  render::VideoOptions& v = args->video;
  CLI::App* cmd = app.add_subcommand(
      "render", "Render the approach of a logged run to an H.264 MP4 and/or PNG frames");
  cmd->add_option("log", args->log, "Run directory (holding log.csv) or a log.csv file")
      ->required();
  cmd->add_option("--video", v.video_path, "MP4 file to write");
  cmd->add_option("--frames", v.frames_dir, "Directory to write frame_NNNNNN.png into");
  cmd->add_option("--camera", args->camera, CameraList())->capture_default_str();
  cmd->add_option("--width", v.width_px, "Frame width, pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--height", v.height_px, "Frame height, pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--fps", v.fps, "Frames per second of flight time")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 240.0));
  cmd->add_option("--start-x", v.start_x_m, "Start where the flight reaches this x, m");
  cmd->add_option("--end-x", v.end_x_m, "End where the flight reaches this x, m");
  cmd->add_option("--assets", v.asset_dir, "Directory holding helicopter.glb and airfield.glb");
  cmd->add_option("--ffmpeg", v.ffmpeg, "ffmpeg program (name on PATH or path)")
      ->capture_default_str();
  // OSMesa's llvmpipe offers GL_MAX_SAMPLES = 4 and rounds 2 and 3 up to 4 (the same frames,
  // measured): the renderer refuses more only after the log is read, so this says it first.
  cmd->add_option("--samples", v.samples,
                  "Samples per pixel, 1 to 4: 1 smooths the edges by FXAA instead (default); 2 "
                  "to 4 are MSAA, which OSMesa draws with 4 samples, ~2x slower")
      ->capture_default_str()
      ->check(CLI::Range(1, 4));
  cmd->add_option("--threads", v.render_threads, "Renderers drawing alternate frames")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  cmd->add_option("--crf", v.crf, "x264 quality (lower: better, bigger)")
      ->capture_default_str()
      ->check(CLI::Range(0, 51));
  cmd->add_option("--preset", v.preset, "x264 preset")
      ->capture_default_str()
      ->check(CLI::IsMember({"ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                             "slow", "slower", "veryslow", "placebo"}));
  cmd->add_flag("--no-overlay", args->no_overlay, "Leave out the text panel and strip chart");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress output");
  args->output.AddTo(cmd);
  // Hidden: `vtolsim run --video` renders its staged run into the video file it has staged.
  cmd->add_option("--staged-video", args->staged_video)->group("");
  cmd->callback([args, exit_code] {
    *exit_code = Guarded([&] {
      if (args->video.video_path.empty() && args->video.frames_dir.empty() &&
          args->staged_video.empty()) {
        throw InputError("give --video FILE.mp4 and/or --frames DIR");
      }
      return RunRender(*args);
    });
  });
}

}  // namespace vtol::cli
