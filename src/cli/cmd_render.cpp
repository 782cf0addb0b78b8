// `vtolsim render RUN_DIR_OR_LOG`: the approach video (and/or PNG frames) of a logged run.
#include <fmt/format.h>

#include <optional>
#include <string>

#include "base/excerpt.h"
#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/video_args.h"
#include "render/frame_times.h"
#include "render/ghost.h"
#include "render/png_sequence.h"
#include "render/video.h"

namespace vtol::cli {
namespace {

// The log, the outputs, and the one set of video options (cli/video_args.h).
struct RenderArgs {
  std::string log;
  std::string ghost_log;  // with --compare: the run drawn as a translucent ghost
  bool compare = false;
  std::string video_path;
  std::string frames_dir;
  std::string staged_video;  // `vtolsim run --video`: write exactly here, the caller commits
  VideoArgs video;
  OutputOptions output;
};

render::VideoOptions ToVideoOptions(const VideoArgs& a) {
  render::VideoOptions o;
  // The camera was checked as one of CameraNames() by its option.
  o.camera = render::ParseCameraKind(a.camera).value_or(render::video_defaults::kCamera);
  o.width_px = a.width_px;
  o.height_px = a.height_px;
  o.fps = a.fps;
  o.segment = {a.start_x_m, a.end_x_m, a.start_t_s, a.end_t_s};
  if (!a.asset_dir.empty()) o.asset_dir = a.asset_dir;
  o.ffmpeg = a.ffmpeg;
  o.samples = a.samples;
  o.render_threads = a.render_threads;
  o.crf = a.crf;
  o.preset = a.preset;
  o.overlay = !a.no_overlay;
  o.progress = !a.quiet;
  return o;
}

int RunRender(const RenderArgs& args) {
  args.video.Check(!args.video_path.empty() || !args.staged_video.empty());
  render::VideoOptions options = ToVideoOptions(args.video);
  // Both outputs are checked before the first frame, and written under temporary names.
  std::optional<base::FileOutput> video;
  std::optional<base::OutputSet> frames;
  if (!args.staged_video.empty()) {
    options.video_path = args.staged_video;
  } else if (!args.video_path.empty()) {
    video.emplace(args.video_path, args.output.policy());
    options.video_path = video->temp_path();
  }
  if (!args.frames_dir.empty()) options.frames_dir = args.frames_dir;  // staged below
  render::RenderStats stats;
  try {
    // What the options alone decide (the memory of the frames) before the log is read.
    render::CheckVideoOptions(options);
    const render::FlightLog log = render::ReadFlightLog(args.log);
    std::optional<render::GhostRun> ghost;
    if (args.compare) {
      ghost.emplace(render::GhostRun{render::ReadFlightLog(args.ghost_log),
                                     render::RunLabel(args.log), render::RunLabel(args.ghost_log)});
      render::CheckSharedClock(log, ghost->log);  // before any frame is staged
    }
    if (!args.frames_dir.empty()) {
      frames.emplace(args.frames_dir, "render --frames", base::Placement::kOwnDirectory,
                     args.output.policy());
      options.frames_dir = frames->staging();
      // Each frame's file checked now, not after a render of minutes; the schedule refuses
      // more frames than a video may have before any is staged.
      const int64_t count = render::ScheduleFrames(log, options.fps, options.segment).frame_count;
      for (int64_t i = 0; i < count; ++i) frames->Stage(render::PngSequence::FileName(i));
    }
    stats = render::RenderVideo(log, options, ghost ? &*ghost : nullptr);
  } catch (const render::Error& e) {
    throw InputError(e.what());
  }
  if (video && frames) frames->CheckStaged();  // both checked before either is put in place
  if (video) video->Commit();
  if (frames) frames->Commit();
  if (!args.video.quiet) {
    // The one line of totals: the renderer's progress ends without one (render/progress.h).
    fmt::print(stderr, "vtolsim render: {} frames in {:.1f} s ({:.1f} fps; {})\n", stats.frames,
               stats.wall_s, stats.fps, stats.gl);
  }
  return kExitOk;
}

}  // namespace

void AddRenderCommand(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render the approach of a logged run to an H.264 MP4 and/or PNG frames");
  cmd->add_option("log", args->log, "Run directory (holding log.csv) or a log.csv file")
      ->required();
  cmd->add_option("ghost", args->ghost_log,
                  "With --compare: a second run (directory or log.csv) of the same scene, drawn "
                  "as a translucent ghost at its own pose at the same time");
  cmd->add_flag("--compare", args->compare,
                "Render two runs in one frame: LOG solid (the camera follows it), GHOST "
                "translucent, a legend naming each (e.g. the rigid and point-mass runs of "
                "`vtolsim compare`)");
  cmd->add_option("--video", args->video_path, "MP4 file to write");
  cmd->add_option("--frames", args->frames_dir, "Directory to write frame_NNNNNN.png into");
  // The options `run --video` takes too.
  args->video.AddTo(cmd);
  args->output.AddTo(cmd);
  // Hidden: `vtolsim run --video` renders its staged run into the video file it has staged.
  cmd->add_option("--staged-video", args->staged_video)->group("");
  cmd->callback([args, exit_code] {
    *exit_code = Guarded([&] {
      if (args->video_path.empty() && args->frames_dir.empty() && args->staged_video.empty()) {
        throw InputError("give --video FILE.mp4 and/or --frames DIR");
      }
      if (args->compare && args->ghost_log.empty()) {
        throw InputError("--compare needs a second run: vtolsim render RUN_A RUN_B --compare");
      }
      if (!args->compare && !args->ghost_log.empty()) {
        throw InputError(fmt::format("a second run ({}) is drawn only with --compare",
                                     base::QuotedExcerpt(args->ghost_log)));
      }
      return RunRender(*args);
    });
  });
}

}  // namespace vtol::cli
