// FrameRenderer: draws one frame of the approach (sky, airfield with its windsock in the
// logged wind, helicopter posed from the log, its shadow, the overlay) into an Image. It
// owns the GL context and every GL object, so it must be created, used and destroyed on
// one thread.
#pragma once

#include <filesystem>
#include <memory>

#include "render/camera.h"
#include "render/flight_log.h"
#include "render/ghost.h"
#include "render/image.h"
#include "render/strip_chart.h"

namespace vtol::render {

// Compiled-in defaults: the source tree's assets/ and the DejaVu font of fonts-dejavu-core.
std::filesystem::path DefaultAssetDir();
std::filesystem::path DefaultFontFile();

struct RendererConfig {
  int width_px = 1280;
  int height_px = 720;
  // MSAA samples per pixel; llvmpipe offers 1 or 4. With 1 (the default) the edges are
  // smoothed on the CPU after read-back (FXAA, render/edge_smoothing.h): 4x MSAA doubles
  // llvmpipe's cost of the whole frame.
  int samples = 1;
  bool smooth_edges = true;                             // the FXAA pass, with 1 sample only
  std::filesystem::path asset_dir = DefaultAssetDir();  // helicopter.glb, airfield.glb
  std::filesystem::path font_file = DefaultFontFile();
  bool overlay = true;  // text panel and strip chart
  // Rotor speed shown. The real rotor turns ~4.4 rev/s (264 rpm); at 30 frames/s its three
  // blades would advance 158 deg a frame, beyond the 60 deg at which the eye can still tell
  // which way a 3-blade rotor turns, so the picture strobes or seems to run backwards.
  // 1.5 rev/s advances 18 deg a frame: a smooth, unmistakable spin in opposite directions.
  double rotor_rev_per_s = 1.5;
};

class FrameRenderer {
 public:
  // Loads the assets and creates the context. Throws Error for a missing or unreadable
  // asset or font, an invalid size, or a context OSMesa cannot provide.
  explicit FrameRenderer(const RendererConfig& config);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Draws the state `sample` seen from `camera` into *out. chart may be null (no chart).
  // ghost, if given, is a second run's aircraft drawn translucent in the same frame after
  // the opaque scene, and a legend naming both (render/ghost.h); the camera follows `sample`.
  void Render(const FlightSample& sample, CameraKind camera, const StripChart* chart, Image* out,
              const Ghost* ghost = nullptr);
  // The same from any camera (tests, stills); camera_name labels the overlay.
  void Render(const FlightSample& sample, const Camera& camera, const std::string& camera_name,
              const StripChart* chart, Image* out, const Ghost* ghost = nullptr);

  const RendererConfig& config() const;
  std::string gl_description() const;  // e.g. "OpenGL 4.5 core, llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtol::render
