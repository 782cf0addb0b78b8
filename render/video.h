// The renderer's entry point: a flight log in, an H.264 MP4 and/or a PNG sequence out.
//
//   #include "render/video.h"
//   vtol::render::VideoOptions options;           // 1280x720, 30 fps, chase camera
//   options.video_path = run_dir / "approach.mp4";
//   try {
//     const vtol::render::RenderStats stats = vtol::render::RenderVideo(run_dir, options);
//   } catch (const vtol::render::Error& e) {       // bad log, missing asset, no ffmpeg...
//     std::cerr << "vtolsim: " << e.what() << "\n";  // exit code 2
//   }
//
// The log is a run directory holding log.csv, a log.csv itself, or an in-memory FlightLog
// (for `vtolsim run SCENE --video`, without writing the CSV first). Frame i shows the
// flight at t = t(start_x) + i / fps, interpolated between log rows. The video and the
// frames are written where the options say: the caller gives the staging paths of its
// outputs (base/output_set.h), which put them in place once complete.
// Rendering runs on the calling thread (it creates and owns an OSMesa context); encoding
// runs on a writer thread and in ffmpeg, overlapping the rendering of the next frame.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "render/camera.h"
#include "render/error.h"
#include "render/flight_log.h"
#include "render/frame_renderer.h"
#include "render/frame_times.h"
#include "render/video_defaults.h"

namespace vtol::render {

// Defaults from render/video_defaults.h, which the command line's options share.
struct VideoOptions {
  std::filesystem::path video_path;  // MP4 to write; empty: no video
  std::filesystem::path frames_dir;  // directory for frame_NNNNNN.png; empty: no frames
  CameraKind camera = video_defaults::kCamera;
  int width_px = video_defaults::kWidthPx;  // even, for H.264's 4:2:0 chroma
  int height_px = video_defaults::kHeightPx;
  double fps = video_defaults::kFps;
  // The part of the flight filmed, by range or by time, not both (frame_times.h).
  FrameSegment segment;
  std::filesystem::path asset_dir = DefaultAssetDir();
  std::filesystem::path font_file = DefaultFontFile();
  std::string ffmpeg = video_defaults::kFfmpeg;  // searched on $PATH, or a path
  int samples = video_defaults::kSamples;        // MSAA samples per pixel; 1: FXAA on the CPU
  int crf = video_defaults::kCrf;                // x264 constant-rate factor
  std::string preset = video_defaults::kPreset;
  bool overlay = true;
  int render_threads = video_defaults::kRenderThreads;  // renderers on alternate frames
  double rotor_rev_per_s = 1.5;                         // shown rotor speed; see RendererConfig
  bool progress = true;                                 // progress on stderr
};

struct RenderStats {
  int64_t frames = 0;
  double wall_s = 0.0;  // rendering and encoding, from the first frame to the closed file
  double fps = 0.0;     // frames / wall_s
  std::string gl;       // the GL implementation used
};

// Throws Error when the options cannot make a video: nothing to write, an fps out of range,
// a segment by range and by time at once or ending before it starts, an odd size for H.264,
// or frames beyond the memory cap (render/work_limits.h). From the options alone, so a
// caller checks them before it reads the log or stages any output.
void CheckVideoOptions(const VideoOptions& options);

// Throws Error (with a message for the user) on bad options (CheckVideoOptions), an
// unreadable or corrupt log, more frames than render/work_limits.h allows, a missing asset
// or font, or no ffmpeg; base::OutputFailed when a frame cannot be written or ffmpeg fails
// (a full disk).
RenderStats RenderVideo(const std::filesystem::path& log_csv_or_run_dir,
                        const VideoOptions& options);
RenderStats RenderVideo(const FlightLog& log, const VideoOptions& options);

// A compare video's second run (render/ghost.h): drawn translucent in each frame at its own
// state at the frame's time, beside the first run's aircraft, which the camera follows.
struct GhostRun {
  FlightLog log;
  std::string solid_label;  // the first run's name in the legend
  std::string ghost_label;  // this run's
};

// As above, with the ghost of `ghost` in every frame; the frames are the first log's (its
// start x and end x). Also throws Error when the two logs do not share a clock.
RenderStats RenderVideo(const FlightLog& log, const VideoOptions& options, const GhostRun* ghost);

}  // namespace vtol::render
