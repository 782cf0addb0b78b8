#include "render/work_limits.h"

#include <fmt/format.h>

#include <cstdint>

#include "render/error.h"
#include "render/video.h"

namespace vtol::render {
namespace {

constexpr uint64_t kMiB = uint64_t{1} << 20;

// Bytes per pixel of one renderer's framebuffers: the multisampled colour (RGBA8) and
// depth (32-bit float) take 4 + 4 bytes a sample; the resolved colour 4; the read-back
// 4; with 1 sample the edge smoothing's luma, a float a pixel.
uint64_t RendererBytesPerPixel(uint64_t samples) {
  return 8 * samples + 4 + 4 + (samples == 1 ? 4 : 0);
}

// Frames (RGBA8, 4 bytes a pixel) alive at once: each renderer may be two frames ahead of
// the one handed out (frame_farm.cpp), the writer queues two and writes one
// (frame_writer.h), the render loop holds one and each side keeps a spare.
uint64_t FramesInFlight(uint64_t threads) {
  return 2 * threads + 3 + 1 + 2;
}

// The writers' own copies of the frame being written: PNG's RGB (3) and its encoded bytes
// (at most about 4), the encoder's 4:2:0 planes (1.5, rounded up).
constexpr uint64_t kWriterBytesPerPixel = 3 + 4 + 2;

// What does not grow with the frame, measured at 64x36: the program with OSMesa, LLVM and
// the assets about 85 MB, each renderer's context, llvmpipe's threads and its models on the
// GPU about 34 MB more; rounded up.
constexpr uint64_t kProgramBytes = 96 * kMiB;
constexpr uint64_t kRendererBytes = 40 * kMiB;

}  // namespace

uint64_t RenderMemoryBytes(int width_px, int height_px, int samples, int threads) {
  const uint64_t pixels = static_cast<uint64_t>(width_px) * static_cast<uint64_t>(height_px);
  const uint64_t renderers = static_cast<uint64_t>(threads);
  const uint64_t per_pixel = renderers * RendererBytesPerPixel(static_cast<uint64_t>(samples)) +
                             4 * FramesInFlight(renderers) + kWriterBytesPerPixel;
  // Sizes no option allows still count as too much, not as a product that wrapped around.
  if (pixels > (UINT64_MAX - kProgramBytes) / 2 / per_pixel ||
      renderers > UINT64_MAX / 2 / kRendererBytes) {
    return UINT64_MAX;
  }
  return pixels * per_pixel + kProgramBytes + renderers * kRendererBytes;
}

void CheckRenderMemory(const VideoOptions& options) {
  // The options' ranges are checked where they are given; here only what they add up to.
  if (options.width_px < 1 || options.height_px < 1 || options.samples < 1 ||
      options.render_threads < 1) {
    return;
  }
  const uint64_t bytes = RenderMemoryBytes(options.width_px, options.height_px, options.samples,
                                           options.render_threads);
  if (bytes <= kMaxRenderMemoryBytes) return;
  constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
  throw Error(fmt::format(
      "{}x{} frames with {} sample{} on {} render thread{} need about {:.1f} GiB of memory, "
      "more than the {:.0f} GiB a render may take (render/work_limits.h): lower --width and "
      "--height, --samples or --threads",
      options.width_px, options.height_px, options.samples, options.samples == 1 ? "" : "s",
      options.render_threads, options.render_threads == 1 ? "" : "s",
      static_cast<double>(bytes) / kGiB, static_cast<double>(kMaxRenderMemoryBytes) / kGiB));
}

}  // namespace vtol::render
