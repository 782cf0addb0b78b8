// The options of a video, one set for `vtolsim render` and `vtolsim run --video`, bound in one
// place (AddTo): size, segment, fps, camera, quality, overlay, and the renderer's programs
// and threads. `render` turns them into render::VideoOptions (cmd_render.cpp); `run` hands
// them on to the renderer, a program of its own, as its arguments (Arguments()).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "render/video_defaults.h"

namespace vtol::cli {

struct VideoArgs {
  std::string camera = render::CameraName(render::video_defaults::kCamera);
  int width_px = render::video_defaults::kWidthPx;
  int height_px = render::video_defaults::kHeightPx;
  double fps = render::video_defaults::kFps;
  // The segment filmed: by range or by time (seconds of flight), not both.
  std::optional<double> start_x_m;
  std::optional<double> end_x_m;
  std::optional<double> start_t_s;
  std::optional<double> end_t_s;
  std::string asset_dir;  // empty: the renderer's own (render::DefaultAssetDir)
  std::string ffmpeg = render::video_defaults::kFfmpeg;
  int samples = render::video_defaults::kSamples;
  int render_threads = render::video_defaults::kRenderThreads;
  int crf = render::video_defaults::kCrf;
  std::string preset = render::video_defaults::kPreset;
  bool no_overlay = false;
  bool quiet = false;

  // Adds the options to `cmd`. With `needs` (run's --video), each of them requires it: a
  // --width without a video to apply it to is a mistake, said at once.
  void AddTo(CLI::App* cmd, CLI::Option* needs = nullptr);

  // Throws InputError for what the options alone refuse, before any work: a segment by range
  // and by time at once, or (`video`: an MP4 is written) an odd width or height, which
  // H.264's 4:2:0 chroma cannot take. The renderer checks these again (render/video.h).
  void Check(bool video) const;

  // The options as arguments of vtolsim-render: `run --video` passes them on.
  std::vector<std::string> Arguments() const;
};

}  // namespace vtol::cli
