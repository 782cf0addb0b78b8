// The caps on a render's work, each checked before any of it starts and refused with an
// Error that names the limit and the option to change (docs/RENDER.md, "Limits"): the
// number of frames (frame_times.cpp, once the log says how long the flight is) and the
// memory of a render, from the options alone (CheckRenderMemory, before the log is read).
#pragma once

#include <cstdint>

namespace vtol::render {

struct VideoOptions;

// The most frames a video may have: an hour of flight, the longest run vtolsim flies
// (sim.max_time_s is at most 3600 s), at the highest frame rate --fps takes (240). About 6
// hours of rendering at 1280x720 on 2 cores; a longer flight is rendered in parts
// (--start-x/--end-x) or at a lower --fps.
inline constexpr int64_t kMaxFrames = 3600 * 240;

// The most memory a render may take, as RenderMemoryBytes counts it: a fixed cap, so that
// a render is refused or not alike on every machine, and a fraction of a workstation's.
// 1280x720 takes about 0.27 GB; 3840x2160 with 4 samples on 2 renderers about 1.3 GB;
// 8192x8192 fits with 1 sample on 1 renderer.
inline constexpr uint64_t kMaxRenderMemoryBytes = uint64_t{4} << 30;

// The bytes a render with these settings holds at once, an upper bound of what was measured
// (docs/RENDER.md): each renderer's framebuffers (frame_renderer.h, render_target.h), the
// frames on their way to the writers (frame_farm.h, frame_writer.h), what the writers make
// of one (a PNG, the encoder's 4:2:0 planes), and what does not grow with the frame (the
// program, each renderer's GL context and models). Not ffmpeg, a process of its own.
uint64_t RenderMemoryBytes(int width_px, int height_px, int samples, int threads);

// Throws Error when RenderMemoryBytes of the options exceeds kMaxRenderMemoryBytes, naming
// the estimate, the cap and what to lower.
void CheckRenderMemory(const VideoOptions& options);

}  // namespace vtol::render
