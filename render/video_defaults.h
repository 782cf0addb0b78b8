// The defaults and ranges of a video's options, header-only: render::VideoOptions takes its
// defaults from here, and so does the command line's one set of video options
// (cli/video_args.h), which `vtolsim run --video` passes on to the renderer, a program of its
// own that vtolsim does not link.
#pragma once

#include "render/camera_kind.h"

namespace vtol::render::video_defaults {

inline constexpr CameraKind kCamera = CameraKind::kChase;
inline constexpr int kWidthPx = 1280;  // even, for H.264's 4:2:0 chroma
inline constexpr int kHeightPx = 720;
inline constexpr int kMinSizePx = 16;
inline constexpr int kMaxSizePx = 8192;
inline constexpr double kFps = 30.0;
inline constexpr double kMinFps = 0.1;
inline constexpr double kMaxFps = 240.0;  // work_limits.h's kMaxFrames counts at this rate
inline constexpr const char* kFfmpeg = "ffmpeg";
// OSMesa's llvmpipe offers GL_MAX_SAMPLES = 4 and rounds 2 and 3 up to 4 (the same frames,
// measured); 1 is FXAA on the CPU instead (docs/RENDER.md).
inline constexpr int kSamples = 1;
inline constexpr int kMaxSamples = 4;
inline constexpr int kCrf = 20;  // x264 constant-rate factor, 0 to 51
inline constexpr const char* kPreset = "veryfast";
inline constexpr int kRenderThreads = 2;  // renderers on alternate frames (frame_farm.h)
inline constexpr int kMaxRenderThreads = 16;

}  // namespace vtol::render::video_defaults
