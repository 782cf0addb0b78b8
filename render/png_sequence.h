// PngSequence: writes frames as DIR/frame_000000.png, ... (the --frames output).
#pragma once

#include <filesystem>

#include "render/frame_writer.h"

namespace vtol::render {

class PngSequence : public FrameSink {
 public:
  explicit PngSequence(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void Write(const Image& frame, int64_t index) override;

  static std::string FileName(int64_t index);  // "frame_000042.png"

 private:
  std::filesystem::path dir_;
};

}  // namespace vtol::render
