// Post-process anti-aliasing on the CPU: FXAA 3.11's "quality" algorithm (T. Lottes) run on
// the read-back frame. With one sample per pixel it smooths the geometry's edges for a few
// ms of CPU a frame, where llvmpipe's 4x MSAA doubled the cost of the whole frame.
#pragma once

#include <vector>

#include "render/image.h"

namespace vtol::render {

struct SkipRect {  // pixels x0 <= x < x1, y0 <= y < y1 are left as they are
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Smooths the edges of *image (RGBA, sRGB, rows top to bottom) in place; pixels inside
// `skip` (the overlay's panels, whose text is anti-aliased already) are not changed.
// The scratch buffers are reused between calls to avoid allocations.
void SmoothEdges(Image* image, const std::vector<SkipRect>& skip, std::vector<float>* luma_scratch,
                 std::vector<uint8_t>* copy_scratch);

}  // namespace vtol::render
