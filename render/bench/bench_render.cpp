// Renderer benchmarks (Google Benchmark), never run as tests:
//   build/bin/bench_render [--benchmark_filter=...]
// BM_RenderFrame: one 1280x720 frame per iteration (render, read back, FXAA with one
// sample), by camera (chase, side, tower, approach, cockpit: CameraKind's order) and
// samples. BM_RenderAndEncode: the end-to-end rate of RenderVideo (render, writer thread, ffmpeg
// H.264) over 4 s of the synthetic approach. BM_SmoothEdges and BM_Ycbcr: the passes over a
// read-back chase frame, FXAA on the renderer's thread and YCbCr on the writer's.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "render/edge_smoothing.h"
#include "render/frame_renderer.h"
#include "render/video.h"
#include "render/ycbcr.h"
#include "synthetic_log.h"

namespace {

using vtol::render::CameraKind;

void BM_RenderFrame(benchmark::State& state) {
  const auto camera = static_cast<CameraKind>(state.range(0));
  vtol::render::RendererConfig config;
  config.samples = static_cast<int>(state.range(1));
  vtol::render::FrameRenderer renderer(config);
  const vtol::render::FlightLog log = vtol::render::MakeSyntheticApproach(-600.0, 0.05);
  const vtol::render::StripChart chart(log);
  vtol::render::Image image;
  double t_s = 40.0;
  for (auto _ : state) {
    renderer.Render(vtol::render::SampleAt(log, t_s), camera, &chart, &image);
    benchmark::DoNotOptimize(image.rgba.data());
    t_s += 1.0 / 30.0;
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderFrame)
    ->ArgNames({"camera", "samples"})
    ->Args({0, 1})  // the default: one sample and FXAA
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({3, 1})
    ->Args({4, 1})
    ->Args({0, 4})  // 4x MSAA, for comparison
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The chase frame at t = 40 s, rendered once without FXAA, for the per-frame CPU passes.
const vtol::render::Image& UnsmoothedChaseFrame() {
  static const vtol::render::Image frame = [] {
    vtol::render::RendererConfig config;
    config.smooth_edges = false;
    vtol::render::FrameRenderer renderer(config);
    const vtol::render::FlightLog log = vtol::render::MakeSyntheticApproach(-600.0, 0.05);
    const vtol::render::StripChart chart(log);
    vtol::render::Image image;
    renderer.Render(vtol::render::SampleAt(log, 40.0), CameraKind::kChase, &chart, &image);
    return image;
  }();
  return frame;
}

// FXAA (edge_smoothing.h) on the renderer's thread, the overlay not skipped.
void BM_SmoothEdges(benchmark::State& state) {
  vtol::render::Image image = UnsmoothedChaseFrame();
  std::vector<float> luma;
  std::vector<uint8_t> rows;
  for (auto _ : state) {
    state.PauseTiming();
    image.rgba = UnsmoothedChaseFrame().rgba;
    state.ResumeTiming();
    vtol::render::SmoothEdges(&image, {}, &luma, &rows);
    benchmark::DoNotOptimize(image.rgba.data());
  }
}
BENCHMARK(BM_SmoothEdges)->Unit(benchmark::kMillisecond);

// RGBA -> YCbCr 4:2:0 (ycbcr.h), on the writer's thread before the frame goes to ffmpeg.
void BM_Ycbcr(benchmark::State& state) {
  std::vector<uint8_t> planes;
  for (auto _ : state) {
    vtol::render::ToYcbcr420Bt709(UnsmoothedChaseFrame(), &planes);
    benchmark::DoNotOptimize(planes.data());
  }
}
BENCHMARK(BM_Ycbcr)->Unit(benchmark::kMillisecond);

void BM_RenderAndEncode(benchmark::State& state) {
  const vtol::render::FlightLog log = vtol::render::MakeSyntheticApproach(-600.0, 0.05);
  vtol::render::VideoOptions options;
  options.video_path = std::filesystem::temp_directory_path() /
                       ("bench_render_" + std::to_string(::getpid()) + ".mp4");
  options.samples = static_cast<int>(state.range(0));
  options.segment.start_x_m = -2000.0;
  options.segment.end_x_m = -1900.0;  // 4 s, 120 frames
  options.progress = false;
  int64_t frames = 0;
  for (auto _ : state) frames += vtol::render::RenderVideo(log, options).frames;
  std::filesystem::remove(options.video_path);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderAndEncode)
    ->ArgName("samples")
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
