#include "render/image.h"

#include <stb_image_write.h>

#include "base/checked_file.h"

namespace vtol::render {

void WritePng(const Image& image, const std::filesystem::path& path) {
  std::vector<uint8_t> rgb(static_cast<size_t>(image.width_px) *
                           static_cast<size_t>(image.height_px) * 3);
  for (size_t i = 0, j = 0; i < image.rgba.size(); i += 4, j += 3) {
    rgb[j] = image.rgba[i];
    rgb[j + 1] = image.rgba[i + 1];
    rgb[j + 2] = image.rgba[i + 2];
  }
  // Encoded in memory and written by us: stb's own file writer ignores a failing fclose.
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<size_t>(size));
  };
  if (stbi_write_png_to_func(append, &png, image.width_px, image.height_px, 3, rgb.data(),
                             image.width_px * 3) == 0) {
    throw std::runtime_error("cannot encode PNG '" + path.string() + "'");
  }
  base::WriteWholeFile(path, png);
}

}  // namespace vtol::render
