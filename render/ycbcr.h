// The frames' sRGB RGBA converted to the YCbCr 4:2:0 planes the H.264 stream carries:
// BT.709 matrix, limited range (Y 16..235, Cb and Cr 16..240), chroma the mean of each 2x2
// block. Done here, in fixed point, rather than by ffmpeg's swscale: the pipe then carries
// 1.5 bytes a pixel instead of 4, and ffmpeg's conversion thread has nothing to do.
#pragma once

#include <cstdint>
#include <vector>

#include "render/image.h"

namespace vtol::render {

// Fills `planes` with Y (w x h bytes), then Cb and Cr (w/2 x h/2 each), rows top to
// bottom. Throws Error unless the width and height are even (H.264 4:2:0 needs them so).
void ToYcbcr420Bt709(const Image& frame, std::vector<uint8_t>* planes);

}  // namespace vtol::render
