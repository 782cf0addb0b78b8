#include "render/ghost_legend.h"

#include <algorithm>
#include <cmath>

namespace vtol::render {
namespace {

// The overlay's panel and text colours (render/overlay.cpp); the line naming the ghost in
// the light blue of nothing else in the panel.
const Rgba kPanel{0.02f, 0.03f, 0.05f, 0.62f};
const Rgba kText{1.0f, 1.0f, 1.0f, 1.0f};
const Rgba kGhostText{0.62f, 0.85f, 1.0f, 1.0f};

}  // namespace

void DrawGhostLegend(OverlayPainter* painter, const std::vector<std::string>& lines, int width_px,
                     std::vector<SkipRect>* covered) {
  if (lines.empty()) return;
  const Font& font = painter->font();
  const float text_px = font.pixel_height();
  const float margin = 0.8f * text_px;
  const float line = 1.3f * text_px;
  float text_w = 0.0f;
  for (const std::string& l : lines) text_w = std::max(text_w, font.Width(l));
  const float x1 = static_cast<float>(width_px) - margin;
  const float x0 = x1 - 2.0f * margin - text_w;
  const float y0 = margin;
  const float y1 = y0 + 2.0f * margin + text_px + line * static_cast<float>(lines.size() - 1);
  painter->Rect(x0, y0, x1, y1, kPanel);
  if (covered != nullptr) {
    covered->push_back(SkipRect{static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0)),
                                static_cast<int>(std::ceil(x1)), static_cast<int>(std::ceil(y1))});
  }
  float y = y0 + margin + text_px;
  for (size_t i = 0; i < lines.size(); ++i) {
    painter->Text(x0 + margin, y, lines[i], i == 1 ? kGhostText : kText);
    y += line;
  }
}

}  // namespace vtol::render
