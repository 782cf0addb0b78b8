#include "render/edge_smoothing.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace vtol::render {
namespace {

// FXAA 3.11 quality settings: the defaults of the reference ("default medium dither").
constexpr float kEdgeThreshold = 0.166f;      // local contrast, relative to the brightest
constexpr float kEdgeThresholdMin = 0.0833f;  // ... and absolute (skips dark noise)
constexpr float kSubpixQuality = 0.5f;        // 0.75 in the reference; less softens textures less
constexpr int kSearchSteps = 10;
constexpr int kStepSize[kSearchSteps] = {1, 1, 1, 1, 1, 2, 2, 2, 4, 8};
constexpr int kBorder = 24;  // the longest walk (the steps' sum, 23) and one pixel across

}  // namespace

__attribute__((target_clones("avx2", "default"))) void SmoothEdges(
    Image* image, const std::vector<SkipRect>& skip, std::vector<float>* luma_scratch,
    std::vector<uint8_t>* copy_scratch) {
  const int w = image->width_px, h = image->height_px;
  if (w < 3 || h < 3) return;
  // The luma with a border of kBorder pixels that repeat the nearest edge pixel, so that the
  // walks along an edge read it unclamped (the border is as wide as the longest walk).
  const std::ptrdiff_t stride = w + 2 * kBorder;
  std::vector<float>& luma = *luma_scratch;
  luma.resize(static_cast<size_t>(stride) * static_cast<size_t>(h + 2 * kBorder));
  float* const origin = luma.data() + kBorder * stride + kBorder;  // pixel (0, 0)
  const uint8_t* in = image->rgba.data();
  for (int y = 0; y < h; ++y) {
    float* row = origin + y * stride;
    const uint8_t* p = in + 4 * static_cast<size_t>(y) * static_cast<size_t>(w);
    for (int x = 0; x < w; ++x) {
      row[x] = (0.299f / 255.0f) * static_cast<float>(p[4 * x]) +
               (0.587f / 255.0f) * static_cast<float>(p[4 * x + 1]) +
               (0.114f / 255.0f) * static_cast<float>(p[4 * x + 2]);
    }
    std::fill(row - kBorder, row, row[0]);
    std::fill(row + w, row + w + kBorder, row[w - 1]);
  }
  for (int b = 1; b <= kBorder; ++b) {
    std::copy_n(origin - kBorder, stride, origin - kBorder - b * stride);
    std::copy_n(origin - kBorder + (h - 1) * stride, stride,
                origin - kBorder + (h - 1 + b) * stride);
  }
  const auto L = [&](int x, int y) { return origin[y * stride + x]; };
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
  std::vector<uint8_t> skipped_row(static_cast<size_t>(w));
  // One flag a column, the first and last never set, rounded up to whole words of eight.
  std::vector<uint8_t> is_edge((static_cast<size_t>(w) + 7) / 8 * 8, 0);
  for (int y = 1; y < h - 1; ++y) {
    std::swap(original_above, original_here);
    std::memcpy(original_here, out + static_cast<size_t>(y) * row_bytes, row_bytes);
    std::fill(skipped_row.begin(), skipped_row.end(), 0);
    for (const SkipRect& r : skip) {
      if (y < r.y0 || y >= r.y1) continue;
      for (int x = std::max(r.x0, 0); x < std::min(r.x1, w); ++x) skipped_row[x] = 1;
    }
    const float* row = origin + y * stride;
    const float* up = row - stride;
    const float* down = row + stride;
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
    // Then the edge pixels, found eight flags at a time: a word of eight zero bytes is
    // skipped whole, and in the others each set flag is one bit.
    for (size_t x0 = 0; x0 < is_edge.size(); x0 += 8) {
      uint64_t flags = 0;
      std::memcpy(&flags, &is_edge[x0], sizeof flags);
      for (; flags != 0; flags &= flags - 1) {
        const int x = static_cast<int>(x0) + std::countr_zero(flags) / 8;
        const float m = row[x], n = up[x], s = down[x], west = row[x - 1], e = row[x + 1];
        const float max_l = std::max({m, n, s, west, e});
        const float min_l = std::min({m, n, s, west, e});
        const float range = max_l - min_l;
        const float nw = up[x - 1], ne = up[x + 1], sw = down[x - 1], se = down[x + 1];
        // Edge orientation: a horizontal edge (luma changes from row to row) or vertical.
        const float edge_horz = std::abs(nw + sw - 2.0f * west) +
                                2.0f * std::abs(n + s - 2.0f * m) + std::abs(ne + se - 2.0f * e);
        const float edge_vert = std::abs(nw + ne - 2.0f * n) +
                                2.0f * std::abs(west + e - 2.0f * m) + std::abs(sw + se - 2.0f * s);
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
          if (horizontal)
            return 0.5f * (L(x + along, y) + L(x + along, y + across)) - luma_local_avg;
          return 0.5f * (L(x, y + along) + L(x + across, y + along)) - luma_local_avg;
        };
        // Each way on its own: a loop with one exit.
        const auto walk = [&](int sign, int* dist, float* end) {
          for (int i = 0; i < kSearchSteps; ++i) {
            *dist += kStepSize[i];
            *end = edge_luma(sign * *dist);
            if (std::abs(*end) >= gradient_scaled) return;
          }
        };
        int dist_neg = 0, dist_pos = 0;
        float end_neg = 0.0f, end_pos = 0.0f;
        walk(-1, &dist_neg, &end_neg);
        walk(1, &dist_pos, &end_pos);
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
}

}  // namespace vtol::render
