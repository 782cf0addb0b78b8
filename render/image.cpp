#include "render/image.h"

#include <stb_image_write.h>

#include "render/error.h"

namespace vtol::render {

void WritePng(const Image& image, const std::filesystem::path& path) {
  std::vector<uint8_t> rgb(static_cast<size_t>(image.width_px) *
                           static_cast<size_t>(image.height_px) * 3);
  for (size_t i = 0, j = 0; i < image.rgba.size(); i += 4, j += 3) {
    rgb[j] = image.rgba[i];
    rgb[j + 1] = image.rgba[i + 1];
    rgb[j + 2] = image.rgba[i + 2];
  }
  if (stbi_write_png(path.string().c_str(), image.width_px, image.height_px, 3, rgb.data(),
                     image.width_px * 3) == 0) {
    throw Error("cannot write PNG '" + path.string() + "'");
  }
}

}  // namespace vtol::render
