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
#include "base/units.h"

namespace vtol::render {
namespace {

const Rgba kPanel{0.02f, 0.03f, 0.05f, 0.62f};
const Rgba kLabel{0.7f, 0.75f, 0.82f, 1.0f};
const Rgba kValue{1.0f, 1.0f, 1.0f, 1.0f};
const Rgba kPhase{1.0f, 0.78f, 0.2f, 1.0f};
const Rgba kWarning{1.0f, 0.35f, 0.25f, 1.0f};

// The wind lines' labels: x and z as the log's W_x, W_z, z positive down.
constexpr const char* kWindLabel = "wind x, z (down +)";
constexpr const char* kGustLabel = "gust x, z (down +)";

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

std::string OutsideTablesText(const FlightSample& sample) {
  std::string text;
  const auto add = [&](const char* name, double value_mps, double beyond_mps, double unit_mps,
                       const char* unit) {
    if (!(std::abs(beyond_mps) > base::kTableExcessTolerance_mps) || !std::isfinite(value_mps)) {
      return;
    }
    text += fmt::format("{}{} {:.0f} {} {} {:.0f} {}", text.empty() ? "outside tables: " : ", ",
                        name, value_mps / unit_mps, unit, beyond_mps < 0 ? "<" : ">",
                        (value_mps - beyond_mps) / unit_mps, unit);
  };
  add("Vx", sample.vx_air_mps, sample.vx_beyond_table_mps, units::kMpsPerKnot, "kt");
  add("Vz", sample.vz_air_mps, sample.vz_beyond_table_mps, units::kMpsPerFpm, "ft/min");
  return text;
}

float OverlayTextPx(int height_px) {
  return std::max(10.0f, std::round(20.0f * static_cast<float>(height_px) / 720.0f));
}

std::vector<OverlayRow> OverlayRows(const FlightSample& sample, const std::string& camera_name) {
  std::vector<OverlayRow> rows = {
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
  };
  const auto add_wind = [&](const char* label, double x_mps, double z_mps) {
    if (!std::isfinite(x_mps) && !std::isfinite(z_mps)) return;
    // z with the unit at the panel's edge, x in the column before it.
    rows.push_back({label, FormatReading(z_mps, "{:+.1f} m/s"), FormatReading(x_mps, "{:+.1f}")});
  };
  add_wind(kWindLabel, sample.wx_mps, sample.wz_mps);
  add_wind(kGustLabel, sample.gust_x_mps, sample.gust_z_mps);
  rows.insert(rows.end(), {
                              {"\u03B8", FormatReading(sample.theta_deg, "{:+.2f}\u00B0")},
                              {"\u03B4c collective", FormatReading(sample.dc_cm, "{:+.2f} cm")},
                              {"\u03B4e longitudinal", FormatReading(sample.de_cm, "{:+.2f} cm")},
                              {"camera", camera_name},
                          });
  return rows;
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
  const float margin = 0.8f * text_px;
  const std::vector<OverlayRow> rows = OverlayRows(sample, camera_name);
  // Lines 1.3 text heights apart, closer (down to 1.1) where the panel would run off the
  // bottom of a small frame: the wind's lines make it two lines longer.
  const float fit =
      (static_cast<float>(height_px) - 4.0f * margin) / static_cast<float>(rows.size() + 1);
  const float line = std::clamp(fit, 1.1f * text_px, 1.3f * text_px);
  // Columns sized for the widest reading each can hold, not for this frame's, so that the
  // panel keeps its size through a video ("+" is wider than "-").
  float label_w = 0.0f, value_w = font.Width("-0000.00 m/s");
  const float wind_gap = 0.6f * text_px, wind_z_w = font.Width("+00.0 m/s");
  for (const OverlayRow& row : rows) {
    label_w = std::max(label_w, font.Width(row.label));
    if (!row.first_value.empty()) {
      value_w = std::max(value_w, font.Width("+00.0") + wind_gap + wind_z_w);
    }
  }
  label_w += text_px;
  const float x0 = margin, y0 = margin;
  const float x1 = x0 + 2.0f * margin + label_w + value_w;
  const float y1 = y0 + 2.0f * margin + line * static_cast<float>(rows.size() + 1);
  painter->Rect(x0, y0, x1, y1, kPanel);
  cover(x0, y0, x1, y1);
  // Below the panel, while the tables are being held at their edge.
  if (const std::string outside = OutsideTablesText(sample); !outside.empty()) {
    const float top = y1 + 0.5f * margin;
    const float right = std::max(x1, x0 + 2.0f * margin + font.Width(outside));
    painter->Rect(x0, top, right, top + 2.0f * margin + text_px, kPanel);
    cover(x0, top, right, top + 2.0f * margin + text_px);
    painter->Text(x0 + margin, top + margin + text_px, outside, kWarning);
  }
  float y = y0 + margin + text_px;
  // The phase has the header row to itself: "FINAL DECELERATION" fills it.
  painter->Text(x0 + margin, y, PhaseLabel(sample.phase), kPhase);
  for (const OverlayRow& row : rows) {
    y += line;
    painter->Text(x0 + margin, y, row.label, kLabel);
    painter->Text(x1 - margin - font.Width(row.value), y, row.value, kValue);
    if (!row.first_value.empty()) {
      const float right = x1 - margin - wind_z_w - wind_gap;
      painter->Text(right - font.Width(row.first_value), y, row.first_value, kValue);
    }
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
