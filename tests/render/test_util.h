// Helpers shared by the renderer tests: scratch directories, CSV files, pixel classes.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "render/image.h"

namespace vtol::render::testing {

// A fresh directory under the system temp dir, removed with everything in it at the end.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("vtol_render_" + std::string(info ? info->name() : "test") + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // Every entry of the directory, for "nothing was left behind" checks.
  size_t EntryCount() const {
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path_)) ++n;
    return n;
  }

 private:
  std::filesystem::path path_;
};

inline void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

struct Rgb {
  int r, g, b;
};

inline Rgb PixelAt(const Image& image, int x, int y) {
  const uint8_t* p = image.Pixel(x, y);
  return {p[0], p[1], p[2]};
}

inline std::string Describe(const Rgb& c) {
  return "rgb(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

// Coarse colour classes of the scene's surfaces (sRGB 0..255).
inline bool IsSky(const Rgb& c) {
  return c.b > c.r + 20 && c.b > 140;
}
inline bool IsGrass(const Rgb& c) {
  return c.g > c.b + 15 && c.g >= c.r;
}
inline bool IsNeutral(const Rgb& c, int tolerance = 22) {
  return std::abs(c.r - c.g) <= tolerance && std::abs(c.g - c.b) <= tolerance &&
         std::abs(c.r - c.b) <= tolerance;
}
inline bool IsWhitePaint(const Rgb& c) {
  return IsNeutral(c) && c.g > 150;
}
inline bool IsAsphalt(const Rgb& c) {
  return IsNeutral(c) && c.g < 110;
}

}  // namespace vtol::render::testing
