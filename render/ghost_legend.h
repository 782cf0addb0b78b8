// The compare video's legend: a panel at the top right of the frame saying which aircraft is
// which run (render/ghost.h), and how far the ghost lies from the solid one.
#pragma once

#include <string>
#include <vector>

#include "render/edge_smoothing.h"
#include "render/overlay_painter.h"

namespace vtol::render {

// Batches the panel of `lines` into painter (the caller flushes); covered, if given,
// receives its rectangle (left alone by the edge smoothing).
void DrawGhostLegend(OverlayPainter* painter, const std::vector<std::string>& lines, int width_px,
                     std::vector<SkipRect>* covered = nullptr);

}  // namespace vtol::render
