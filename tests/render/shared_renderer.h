// The one FrameRenderer of a suite of frame tests: creating one (its GL context, the
// assets) costs ~1 s, so each suite makes one and its tests share it. Frames are
// kFrameW x kFrameH without the overlay, the pixels under test free of text. A suite's
// fixture derives from SharedRendererTest.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "render/frame_renderer.h"

namespace vtol::render::testing {

inline constexpr int kFrameW = 320, kFrameH = 180;

class SharedRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    RendererConfig config;
    config.width_px = kFrameW;
    config.height_px = kFrameH;
    config.overlay = false;
    renderer_ = std::make_unique<FrameRenderer>(config);
  }
  static void TearDownTestSuite() { renderer_.reset(); }
  static FrameRenderer& renderer() { return *renderer_; }

 private:
  static inline std::unique_ptr<FrameRenderer> renderer_;
};

}  // namespace vtol::render::testing
