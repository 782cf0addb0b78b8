#include "render/edge_smoothing.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace vtol::render {
namespace {

// FXAA 3.11 quality settings: the defaults of the reference ("default medium dither").
constexpr float kEdgeThreshold = 0.166f;      // local contrast, relative to the brightest
constexpr float kEdgeThresholdMin = 0.0833f;  // ... and absolute (skips dark noise)
constexpr float kSubpixQuality = 0.5f;        // 0.75 in the reference; less softens textures less
constexpr int kSearchSteps = 10;
constexpr int kStepSize[kSearchSteps] = {1, 1, 1, 1, 1, 2, 2, 2, 4, 8};

}  // namespace

void SmoothEdges(Image* image, const std::vector<SkipRect>& skip, std::vector<float>* luma_scratch,
                 std::vector<uint8_t>* copy_scratch) {
  const int w = image->width_px, h = image->height_px;
  if (w < 3 || h < 3) return;
  const size_t pixels = static_cast<size_t>(w) * static_cast<size_t>(h);
  std::vector<float>& luma = *luma_scratch;
  luma.resize(pixels);
  const uint8_t* in = image->rgba.data();
  for (size_t i = 0; i < pixels; ++i) {
    luma[i] = (0.299f / 255.0f) * static_cast<float>(in[4 * i]) +
              (0.587f / 255.0f) * static_cast<float>(in[4 * i + 1]) +
              (0.114f / 255.0f) * static_cast<float>(in[4 * i + 2]);
  }
  // The unmodified colours of the rows above and at the one being smoothed (a pixel's
  // result reads its neighbours across the edge, one row or column away; rows below are
  // not yet changed).
  const size_t row_bytes = 4 * static_cast<size_t>(w);
  std::vector<uint8_t>& rows = *copy_scratch;
  rows.resize(2 * row_bytes);
  uint8_t* out = image->rgba.data();
  uint8_t* original_above = rows.data();
  uint8_t* original_here = rows.data() + row_bytes;
  std::memcpy(original_here, out, row_bytes);  // row 0, never changed
  const auto L = [&](int x, int y) {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return luma[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
  };
  std::vector<uint8_t> skipped_row(static_cast<size_t>(w));
  std::vector<uint8_t> is_edge(static_cast<size_t>(w));
  for (int y = 1; y < h - 1; ++y) {
    std::swap(original_above, original_here);
    std::memcpy(original_here, out + static_cast<size_t>(y) * row_bytes, row_bytes);
    std::fill(skipped_row.begin(), skipped_row.end(), 0);
    for (const SkipRect& r : skip) {
      if (y < r.y0 || y >= r.y1) continue;
      for (int x = std::max(r.x0, 0); x < std::min(r.x1, w); ++x) skipped_row[x] = 1;
    }
    const float* row = &luma[static_cast<size_t>(y) * static_cast<size_t>(w)];
    const float* up = row - w;
    const float* down = row + w;
    // First the cheap local-contrast test for the whole row, in a branch-free loop the
    // compiler vectorizes: most pixels are not on an edge and stop here.
    for (int x = 1; x < w - 1; ++x) {
      const float max_l =
          std::max(std::max(std::max(row[x], up[x]), std::max(down[x], row[x - 1])), row[x + 1]);
      const float min_l =
          std::min(std::min(std::min(row[x], up[x]), std::min(down[x], row[x - 1])), row[x + 1]);
      // Both tests always evaluated (a bitwise and of 0/1 values): no branch to mispredict.
      const uint8_t contrast = max_l - min_l >= std::max(kEdgeThresholdMin, max_l * kEdgeThreshold);
      const uint8_t unskipped = skipped_row[static_cast<size_t>(x)] == 0;
      is_edge[static_cast<size_t>(x)] = contrast & unskipped;
    }
    for (int x = 1; x < w - 1; ++x) {
      if (!is_edge[static_cast<size_t>(x)]) continue;
      const float m = row[x], n = up[x], s = down[x], west = row[x - 1], e = row[x + 1];
      const float max_l = std::max({m, n, s, west, e});
      const float min_l = std::min({m, n, s, west, e});
      const float range = max_l - min_l;
      const float nw = up[x - 1], ne = up[x + 1], sw = down[x - 1], se = down[x + 1];
      // Edge orientation: a horizontal edge (luma changes from row to row) or vertical.
      const float edge_horz = std::abs(nw + sw - 2.0f * west) + 2.0f * std::abs(n + s - 2.0f * m) +
                              std::abs(ne + se - 2.0f * e);
      const float edge_vert = std::abs(nw + ne - 2.0f * n) + 2.0f * std::abs(west + e - 2.0f * m) +
                              std::abs(sw + se - 2.0f * s);
      const bool horizontal = edge_horz >= edge_vert;
      // The neighbours across the edge; step towards the one that differs more.
      float luma_a = horizontal ? n : west, luma_b = horizontal ? s : e;
      const float grad_a = luma_a - m, grad_b = luma_b - m;
      const bool towards_a = std::abs(grad_a) >= std::abs(grad_b);
      const float gradient_scaled = 0.25f * std::max(std::abs(grad_a), std::abs(grad_b));
      const int across = towards_a ? -1 : 1;  // rows (horizontal) or columns (vertical)
      const float luma_local_avg = 0.5f * (m + (towards_a ? luma_a : luma_b));
      // Walk along the edge both ways on the line halfway between this pixel and its
      // neighbour across, until the average luma there departs from the edge's.
      const auto edge_luma = [&](int along) {
        if (horizontal) return 0.5f * (L(x + along, y) + L(x + along, y + across)) - luma_local_avg;
        return 0.5f * (L(x, y + along) + L(x + across, y + along)) - luma_local_avg;
      };
      int dist_neg = 0, dist_pos = 0;
      float end_neg = 0.0f, end_pos = 0.0f;
      bool done_neg = false, done_pos = false;
      for (int i = 0; i < kSearchSteps && !(done_neg && done_pos); ++i) {
        if (!done_neg) {
          dist_neg += kStepSize[i];
          end_neg = edge_luma(-dist_neg);
          done_neg = std::abs(end_neg) >= gradient_scaled;
        }
        if (!done_pos) {
          dist_pos += kStepSize[i];
          end_pos = edge_luma(dist_pos);
          done_pos = std::abs(end_pos) >= gradient_scaled;
        }
      }
      const float span = static_cast<float>(dist_neg + dist_pos);
      const bool nearer_neg = dist_neg < dist_pos;
      const float dist = static_cast<float>(std::min(dist_neg, dist_pos));
      const bool m_below = m - luma_local_avg < 0.0f;
      const bool good_span = ((nearer_neg ? end_neg : end_pos) < 0.0f) != m_below;
      const float edge_offset = good_span ? 0.5f - dist / span : 0.0f;
      // Sub-pixel aliasing (lone bright or dark pixels): blend by the local contrast.
      const float average = (2.0f * (n + s + west + e) + (nw + ne + sw + se)) / 12.0f;
      const float subpix_c = std::clamp(std::abs(average - m) / range, 0.0f, 1.0f);
      const float subpix_f = (-2.0f * subpix_c + 3.0f) * subpix_c * subpix_c;
      const float subpix = subpix_f * subpix_f * kSubpixQuality;
      const float weight = std::max(edge_offset, subpix);
      if (weight <= 0.0f) continue;
      const int ox = horizontal ? x : x + across, oy = horizontal ? y + across : y;
      const uint8_t* here = original_here + 4 * static_cast<size_t>(x);
      const uint8_t* other = (oy < y    ? original_above
                              : oy == y ? original_here
                                        : out + static_cast<size_t>(oy) * row_bytes) +
                             4 * static_cast<size_t>(ox);
      uint8_t* dst = out + static_cast<size_t>(y) * row_bytes + 4 * static_cast<size_t>(x);
      for (int c = 0; c < 3; ++c) {
        const float v = static_cast<float>(here[c]) +
                        weight * (static_cast<float>(other[c]) - static_cast<float>(here[c]));
        dst[c] = static_cast<uint8_t>(v + 0.5f);
      }
    }
  }
}

}  // namespace vtol::render
