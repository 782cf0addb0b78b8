#include "render/strip_chart.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace vtol::render {
namespace {

constexpr size_t kMaxPoints = 600;
const Rgba kPanel{0.02f, 0.03f, 0.05f, 0.62f};
const Rgba kGrid{1.0f, 1.0f, 1.0f, 0.16f};
const Rgba kLabel{0.85f, 0.88f, 0.92f, 1.0f};
const Rgba kNominal{0.35f, 0.8f, 1.0f, 1.0f};
const Rgba kFlown{1.0f, 0.78f, 0.2f, 1.0f};
const Rgba kRunway{0.6f, 0.6f, 0.6f, 0.9f};

}  // namespace

float NiceStep(float span, int ticks) {
  const float raw = span / static_cast<float>(std::max(ticks, 1));
  const float magnitude = std::pow(10.0f, std::floor(std::log10(raw)));
  for (const float m : {1.0f, 2.0f, 5.0f}) {
    if (m * magnitude >= raw) return m * magnitude;
  }
  return 10.0f * magnitude;
}

StripChart::StripChart(const FlightLog& log) {
  const size_t n = log.size();
  const size_t stride = std::max<size_t>(1, n / kMaxPoints);
  for (size_t i = 0; i < n; i += stride) {
    flown_.push_back({static_cast<float>(log.x_m[i]), static_cast<float>(log.h_m[i]), log.t_s[i]});
    if (std::isfinite(log.hn_m[i])) {
      nominal_.push_back(
          {static_cast<float>(log.x_m[i]), static_cast<float>(log.hn_m[i]), log.t_s[i]});
    }
  }
  if (flown_.back().t_s != log.t_s.back()) {
    flown_.push_back(
        {static_cast<float>(log.x_m.back()), static_cast<float>(log.h_m.back()), log.t_s.back()});
  }
  const auto [x_lo, x_hi] = std::minmax_element(log.x_m.begin(), log.x_m.end());
  float h_top = static_cast<float>(*std::max_element(log.h_m.begin(), log.h_m.end()));
  for (const Point& p : nominal_) h_top = std::max(h_top, p.h_m);
  x_step_m_ = NiceStep(static_cast<float>(*x_hi - *x_lo), 5);
  x_min_m_ = std::floor(static_cast<float>(*x_lo) / x_step_m_) * x_step_m_;
  x_max_m_ =
      std::max(std::ceil(static_cast<float>(*x_hi) / x_step_m_) * x_step_m_, x_min_m_ + x_step_m_);
  h_step_m_ = NiceStep(std::max(h_top, 1.0f), 4);
  h_max_m_ = std::ceil(std::max(h_top, 1.0f) * 1.05f / h_step_m_) * h_step_m_;
}

void StripChart::Draw(OverlayPainter* painter, const PixelRect& area,
                      const FlightSample& now) const {
  const Font& font = painter->font();
  const float text_px = font.pixel_height();
  const float pad = 0.5f * text_px;
  painter->Rect(area.x0, area.y0, area.x1, area.y1, kPanel);
  // Plot box: room on the left for altitude labels, at the bottom for range labels.
  const float left = area.x0 + pad + font.Width("0000");
  const float right = area.x1 - pad;
  const float top = area.y0 + pad + 1.7f * text_px;
  const float bottom = area.y1 - pad - 1.1f * text_px;
  const auto to_px = [&](float x_m, float h_m) {
    return Vec2f(left + (x_m - x_min_m_) / (x_max_m_ - x_min_m_) * (right - left),
                 bottom - std::clamp(h_m / h_max_m_, -0.02f, 1.02f) * (bottom - top));
  };
  painter->Text(area.x0 + pad, area.y0 + pad + 0.8f * text_px, "altitude h vs range x [m]", kLabel);
  for (float h = 0.0f; h <= h_max_m_ + 0.5f * h_step_m_; h += h_step_m_) {
    const Vec2f p = to_px(x_min_m_, h);
    painter->Rect(left, p.y() - 0.5f, right, p.y() + 0.5f, kGrid);
    const std::string label = fmt::format("{:.0f}", h);
    painter->Text(left - 0.25f * text_px - font.Width(label), p.y() + 0.35f * text_px, label,
                  kLabel);
  }
  for (float x = x_min_m_; x <= x_max_m_ + 0.5f * x_step_m_; x += x_step_m_) {
    const Vec2f p = to_px(x, 0.0f);
    painter->Rect(p.x() - 0.5f, top, p.x() + 0.5f, bottom, kGrid);
    const std::string label = fmt::format("{:.0f}", x);
    painter->Text(p.x() - 0.5f * font.Width(label), bottom + 1.05f * text_px, label, kLabel);
  }
  // The runway surface from the threshold on, where the chart reaches it.
  const Vec2f runway0 = to_px(std::max(-90.0f, x_min_m_), 0.0f);
  const Vec2f runway1 = to_px(std::min(1500.0f, x_max_m_), 0.0f);
  if (runway1.x() > runway0.x())
    painter->Rect(runway0.x(), bottom - 1.5f, runway1.x(), bottom + 1.5f, kRunway);

  const float line_px = std::max(1.5f, 0.12f * text_px);
  std::vector<Vec2f> points;
  for (const Point& p : nominal_) points.push_back(to_px(p.x_m, p.h_m));
  painter->Polyline(points, line_px, kNominal);
  points.clear();
  for (const Point& p : flown_) {
    if (p.t_s > now.t_s) break;
    points.push_back(to_px(p.x_m, p.h_m));
  }
  const Vec2f current = to_px(static_cast<float>(now.x_m), static_cast<float>(now.h_m));
  points.push_back(current);
  painter->Polyline(points, line_px * 1.3f, kFlown);
  const float dot = 0.3f * text_px;
  painter->Rect(current.x() - dot, current.y() - dot, current.x() + dot, current.y() + dot, kFlown);
  // Legend, top right.
  float x = right - font.Width("flown   nominal") - 2.5f * text_px;
  const float y = area.y0 + pad + 0.8f * text_px;
  painter->Rect(x, y - 0.35f * text_px - 1.0f, x + text_px, y - 0.35f * text_px + 1.0f, kFlown);
  x = painter->Text(x + 1.2f * text_px, y, "flown", kLabel) + 0.8f * text_px;
  painter->Rect(x, y - 0.35f * text_px - 1.0f, x + text_px, y - 0.35f * text_px + 1.0f, kNominal);
  painter->Text(x + 1.2f * text_px, y, "nominal", kLabel);
}

}  // namespace vtol::render
