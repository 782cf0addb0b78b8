#include "render/overlay.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <utility>
#include <vector>

#include "base/log_schema.h"

namespace vtol::render {
namespace {

const Rgba kPanel{0.02f, 0.03f, 0.05f, 0.62f};
const Rgba kLabel{0.7f, 0.75f, 0.82f, 1.0f};
const Rgba kValue{1.0f, 1.0f, 1.0f, 1.0f};
const Rgba kPhase{1.0f, 0.78f, 0.2f, 1.0f};

}  // namespace

std::string PhaseLabel(std::string phase) {
  if (phase.empty()) return "--";
  std::transform(phase.begin(), phase.end(), phase.begin(), [](unsigned char c) {
    return c == '-' ? ' ' : static_cast<char>(std::toupper(c));
  });
  return phase;
}

std::string FormatReading(double value, const char* format) {
  if (!std::isfinite(value)) return "--";
  std::string text = fmt::format(fmt::runtime(format), value);
  const size_t minus = text.find('-');
  if (value < 0.0 && minus != std::string::npos && std::strtod(text.c_str(), nullptr) == 0.0) {
    if (std::string_view(format).find(":+") != std::string_view::npos) {
      text[minus] = '+';
    } else {
      text.erase(minus, 1);
    }
  }
  return text;
}

float OverlayTextPx(int height_px) {
  return std::max(10.0f, std::round(20.0f * static_cast<float>(height_px) / 720.0f));
}

void DrawOverlay(OverlayPainter* painter, const FlightSample& sample, const StripChart* chart,
                 const std::string& camera_name, int width_px, int height_px,
                 std::vector<SkipRect>* covered) {
  const auto cover = [&](float x0, float y0, float x1, float y1) {
    if (covered == nullptr) return;
    covered->push_back(SkipRect{static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0)),
                                static_cast<int>(std::ceil(x1)), static_cast<int>(std::ceil(y1))});
  };
  const Font& font = painter->font();
  const float text_px = font.pixel_height();
  const float margin = 0.8f * text_px, line = 1.3f * text_px;
  const std::vector<std::pair<std::string, std::string>> rows = {
      {"time", FormatReading(sample.t_s, "{:.2f} s")},
      {"range", FormatReading(-sample.x_m, "{:.0f} m")},
      {"altitude", FormatReading(sample.h_m, "{:.1f} m")},
      // The guidance error the strip chart is too coarse to show; none once on the gear
      // (the nominal path ends at h = 0, the c.g. rests 2 m up). A log without phases
      // shows the 2 m.
      {"h \u2212 nominal",
       FormatReading(sample.phase == base::kOnGroundPhase ? std::nan("") : sample.h_m - sample.hn_m,
                     "{:+.2f} m")},
      {"Vx", FormatReading(sample.vx_mps, "{:.2f} m/s")},
      {"Vz (descent +)", FormatReading(sample.vz_mps, "{:+.2f} m/s")},
      {"\u03B8", FormatReading(sample.theta_deg, "{:+.2f}\u00B0")},
      {"\u03B4c collective", FormatReading(sample.dc_cm, "{:+.2f} cm")},
      {"\u03B4e longitudinal", FormatReading(sample.de_cm, "{:+.2f} cm")},
      {"camera", camera_name},
  };
  const float label_w = font.Width("\u03B4e longitudinal") + text_px;
  const float value_w = font.Width("-0000.00 m/s");
  const float x0 = margin, y0 = margin;
  const float x1 = x0 + 2.0f * margin + label_w + value_w;
  const float y1 = y0 + 2.0f * margin + line * static_cast<float>(rows.size() + 1);
  painter->Rect(x0, y0, x1, y1, kPanel);
  cover(x0, y0, x1, y1);
  float y = y0 + margin + text_px;
  // The phase has the header row to itself: "FINAL DECELERATION" fills it.
  painter->Text(x0 + margin, y, PhaseLabel(sample.phase), kPhase);
  for (const auto& [label, value] : rows) {
    y += line;
    painter->Text(x0 + margin, y, label, kLabel);
    painter->Text(x1 - margin - font.Width(value), y, value, kValue);
  }
  if (chart != nullptr) {
    const float w = std::round(0.36f * static_cast<float>(width_px));
    const float h = std::round(0.30f * static_cast<float>(height_px));
    const auto right = static_cast<float>(width_px) - margin;
    const auto bottom = static_cast<float>(height_px) - margin;
    chart->Draw(painter, PixelRect{right - w, bottom - h, right, bottom}, sample);
    cover(right - w, bottom - h, right, bottom);
  }
}

}  // namespace vtol::render
