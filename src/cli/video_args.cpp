#include "cli/video_args.h"

#include <fmt/format.h>

#include "base/excerpt.h"
#include "base/input_error.h"

namespace vtol::cli {

namespace defaults = render::video_defaults;

void VideoArgs::AddTo(CLI::App* cmd, CLI::Option* needs) {
  const std::string group = "Video";
  const auto add = [&](CLI::Option* option) {
    option->group(group);
    if (needs) option->needs(needs);
    return option;
  };
  const std::string cameras = fmt::format("{}", fmt::join(render::CameraNames(), ", "));
  // Each camera in a few words; what they do in full is docs/RENDER.md, "Cameras".
  add(cmd->add_option("--camera", camera,
                      fmt::format("Camera: {} (tower: from the control tower; approach: from "
                                  "beside the threshold, up the glide slope; both track and zoom)",
                                  cameras))
          ->capture_default_str()
          ->check(CLI::Validator(
              [cameras](std::string& name) -> std::string {
                if (render::ParseCameraKind(name)) return {};
                return fmt::format("unknown camera {} (the cameras: {})", base::QuotedExcerpt(name),
                                   cameras);
              },
              "", "CAMERA")));
  add(cmd->add_option("--width", width_px, "Frame width, pixels (even for a video)")
          ->capture_default_str()
          ->check(CLI::Range(defaults::kMinSizePx, defaults::kMaxSizePx)));
  add(cmd->add_option("--height", height_px, "Frame height, pixels (even for a video)")
          ->capture_default_str()
          ->check(CLI::Range(defaults::kMinSizePx, defaults::kMaxSizePx)));
  add(cmd->add_option("--fps", fps, "Frames per second of flight time")
          ->capture_default_str()
          ->check(CLI::Range(defaults::kMinFps, defaults::kMaxFps)));
  // A segment by range or by time, not both: Check() refuses the two at once, with a message
  // that says so (CLI11's "excludes" would name only two of the four options).
  add(cmd->add_option("--start-x", start_x_m, "Start where the flight first reaches this x, m"));
  add(cmd->add_option("--end-x", end_x_m, "End where the flight first reaches this x, m"));
  add(cmd->add_option("--start-t", start_t_s,
                      "Start at this time of flight, s (the log's t_s); not with "
                      "--start-x/--end-x"));
  add(cmd->add_option("--end-t", end_t_s,
                      "End at this time of flight, s (the log's t_s); not with "
                      "--start-x/--end-x"));
  add(cmd->add_option("--assets", asset_dir,
                      "Directory holding helicopter.glb and airfield.glb (default: the shipped "
                      "assets)"));
  add(cmd->add_option("--ffmpeg", ffmpeg, "ffmpeg program (name on PATH or path)")
          ->capture_default_str());
  // llvmpipe draws at most 4 samples: the renderer would refuse more only after reading the
  // log, so the option says it first.
  add(cmd->add_option("--samples", samples,
                      "Samples per pixel, 1 to 4: 1 smooths the edges by FXAA instead (default); "
                      "2 to 4 are MSAA, which OSMesa draws with 4 samples, ~2x slower")
          ->capture_default_str()
          ->check(CLI::Range(1, defaults::kMaxSamples)));
  add(cmd->add_option("--threads", render_threads, "Renderers drawing alternate frames")
          ->capture_default_str()
          ->check(CLI::Range(1, defaults::kMaxRenderThreads)));
  add(cmd->add_option("--crf", crf, "x264 quality (lower: better, bigger)")
          ->capture_default_str()
          ->check(CLI::Range(0, 51)));
  add(cmd->add_option("--preset", preset, "x264 preset")
          ->capture_default_str()
          ->check(CLI::IsMember({"ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                                 "slow", "slower", "veryslow", "placebo"})));
  add(cmd->add_flag("--no-overlay", no_overlay, "Leave out the text panel and strip chart"));
  add(cmd->add_flag("-q,--quiet", quiet, "No progress output from the renderer"));
}

void VideoArgs::Check(bool video) const {
  if ((start_x_m || end_x_m) && (start_t_s || end_t_s)) {
    throw InputError(
        "--start-x/--end-x and --start-t/--end-t: give the segment by range or by time, not "
        "both");
  }
  if (start_x_m && end_x_m && *end_x_m < *start_x_m) {
    throw InputError(
        fmt::format("--end-x {} lies before --start-x {}: the flight's x increases toward the "
                    "runway",
                    *end_x_m, *start_x_m));
  }
  if (start_t_s && end_t_s && *end_t_s < *start_t_s) {
    throw InputError(fmt::format("--end-t {} lies before --start-t {}", *end_t_s, *start_t_s));
  }
  if (video && (width_px % 2 != 0 || height_px % 2 != 0)) {
    throw InputError(
        fmt::format("--width {} --height {}: an H.264 video needs an even width and height",
                    width_px, height_px));
  }
}

std::vector<std::string> VideoArgs::Arguments() const {
  // Numbers as the shortest text that reads back as the same value.
  std::vector<std::string> args = {"--camera",  camera,
                                   "--width",   fmt::format("{}", width_px),
                                   "--height",  fmt::format("{}", height_px),
                                   "--fps",     fmt::format("{}", fps),
                                   "--ffmpeg",  ffmpeg,
                                   "--samples", fmt::format("{}", samples),
                                   "--threads", fmt::format("{}", render_threads),
                                   "--crf",     fmt::format("{}", crf),
                                   "--preset",  preset};
  const auto segment = [&](const char* option, const std::optional<double>& value) {
    if (value) args.insert(args.end(), {option, fmt::format("{}", *value)});
  };
  segment("--start-x", start_x_m);
  segment("--end-x", end_x_m);
  segment("--start-t", start_t_s);
  segment("--end-t", end_t_s);
  if (!asset_dir.empty()) args.insert(args.end(), {"--assets", asset_dir});
  if (no_overlay) args.push_back("--no-overlay");
  if (quiet) args.push_back("--quiet");
  return args;
}

}  // namespace vtol::cli
