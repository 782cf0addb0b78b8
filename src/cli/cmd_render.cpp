// `vtolsim render RUN_DIR_OR_LOG`: the approach video (and/or PNG frames) of a logged run.
#include <iostream>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "render/video.h"

namespace vtol::cli {
namespace {

struct RenderArgs {
  std::string log;
  std::string video;
  std::string frames;
  std::string camera = "chase";
  int width_px = 1280;
  int height_px = 720;
  double fps = 30.0;
  std::optional<double> start_x_m;
  std::optional<double> end_x_m;
  std::string assets;
  std::string ffmpeg = "ffmpeg";
  int samples = 1;
  int threads = 2;
  int crf = 20;
  std::string preset = "veryfast";
  bool no_overlay = false;
  bool quiet = false;
};

int RunRender(const RenderArgs& args) {
  render::VideoOptions options;
  const std::optional<render::CameraKind> camera = render::ParseCameraKind(args.camera);
  if (!camera) {
    std::cerr << "vtolsim render: unknown camera '" << args.camera
              << "' (chase, side, tower or cockpit)\n";
    return kExitBadInput;
  }
  options.camera = *camera;
  options.video_path = args.video;
  options.frames_dir = args.frames;
  options.width_px = args.width_px;
  options.height_px = args.height_px;
  options.fps = args.fps;
  options.start_x_m = args.start_x_m;
  options.end_x_m = args.end_x_m;
  if (!args.assets.empty()) options.asset_dir = args.assets;
  options.ffmpeg = args.ffmpeg;
  options.samples = args.samples;
  options.render_threads = args.threads;
  options.crf = args.crf;
  options.preset = args.preset;
  options.overlay = !args.no_overlay;
  options.progress = !args.quiet;
  try {
    const render::RenderStats stats = render::RenderVideo(args.log, options);
    if (!args.quiet) {
      std::cerr << "vtolsim render: " << stats.frames << " frames in " << stats.wall_s << " s ("
                << stats.fps << " fps; " << stats.gl << ")\n";
    }
  } catch (const render::Error& e) {
    std::cerr << "vtolsim render: " << e.what() << "\n";
    return kExitBadInput;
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
  cmd->add_option("--video", args->video, "MP4 file to write");
  cmd->add_option("--frames", args->frames, "Directory to write frame_NNNNNN.png into");
  cmd->add_option("--camera", args->camera, "chase, side, tower or cockpit")->capture_default_str();
  cmd->add_option("--width", args->width_px, "Frame width, pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--height", args->height_px, "Frame height, pixels")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  cmd->add_option("--fps", args->fps, "Frames per second of flight time")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 240.0));
  cmd->add_option("--start-x", args->start_x_m, "Start where the flight reaches this x, m");
  cmd->add_option("--end-x", args->end_x_m, "End where the flight reaches this x, m");
  cmd->add_option("--assets", args->assets, "Directory holding helicopter.glb and airfield.glb");
  cmd->add_option("--ffmpeg", args->ffmpeg, "ffmpeg program (name on PATH or path)")
      ->capture_default_str();
  cmd->add_option("--samples", args->samples,
                  "MSAA samples per pixel (1: edges smoothed by FXAA instead; 4: MSAA, ~2x slower)")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  cmd->add_option("--threads", args->threads, "Renderers drawing alternate frames")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  cmd->add_option("--crf", args->crf, "x264 quality (lower: better, bigger)")
      ->capture_default_str()
      ->check(CLI::Range(0, 51));
  cmd->add_option("--preset", args->preset, "x264 preset")->capture_default_str();
  cmd->add_flag("--no-overlay", args->no_overlay, "Leave out the text panel and strip chart");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress output");
  cmd->callback([args, exit_code] {
    if (args->video.empty() && args->frames.empty()) {
      std::cerr << "vtolsim render: give --video FILE.mp4 and/or --frames DIR\n";
      *exit_code = kExitBadInput;
      return;
    }
    *exit_code = RunRender(*args);
  });
}

}  // namespace vtol::cli
