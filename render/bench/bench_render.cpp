// Renderer benchmarks (Google Benchmark), never run as tests:
//   build/bin/bench_render [--benchmark_filter=...]
// BM_RenderFrame: one 1280x720 frame per iteration (render, read back, FXAA with one
// sample), by camera (chase, side, tower, approach, cockpit: CameraKind's order) and
// samples. BM_RenderAndEncode: the end-to-end rate of RenderVideo (render, writer thread, ffmpeg
// H.264) over 4 s of the synthetic approach.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "render/frame_renderer.h"
#include "render/video.h"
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
