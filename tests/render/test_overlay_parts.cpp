#include <gtest/gtest.h>

#include <cmath>

#include "render/error.h"
#include "render/font.h"
#include "render/frame_renderer.h"
#include "render/overlay.h"
#include "render/progress.h"
#include "render/strip_chart.h"

namespace vtol::render {
namespace {

TEST(StripChart, NiceStepsAreOneTwoFiveTimesAPowerOfTen) {
  EXPECT_FLOAT_EQ(NiceStep(2900.0f, 5), 1000.0f);
  EXPECT_FLOAT_EQ(NiceStep(250.0f, 4), 100.0f);
  EXPECT_FLOAT_EQ(NiceStep(30.0f, 4), 10.0f);
  EXPECT_FLOAT_EQ(NiceStep(7.0f, 4), 2.0f);
}

TEST(Overlay, ReadingsRoundingToZeroHaveNoMinusSign) {
  EXPECT_EQ(FormatReading(-0.001, "{:.2f} m/s"), "0.00 m/s");
  EXPECT_EQ(FormatReading(-0.001, "{:+.2f} cm"), "+0.00 cm");
  EXPECT_EQ(FormatReading(-0.3, "{:.0f} m"), "0 m");
  EXPECT_EQ(FormatReading(-0.001, "{:>6.2f} m"), " 0.00 m");
  EXPECT_EQ(FormatReading(-0.01, "{:+.2f}\u00B0"), "-0.01\u00B0");
  EXPECT_EQ(FormatReading(-12.5, "{:.1f} m"), "-12.5 m");
  EXPECT_EQ(FormatReading(std::nan(""), "{:.1f} m"), "--");
}

TEST(Overlay, PhaseIsTheLogsLabelOrNoneAtAll) {
  EXPECT_EQ(PhaseLabel("final-deceleration"), "FINAL DECELERATION");
  EXPECT_EQ(PhaseLabel("on-ground"), "ON GROUND");
  EXPECT_EQ(PhaseLabel(""), "--");  // a log without a phase column: nothing guessed
}

// The row labelled `label`, or nullptr.
const OverlayRow* Row(const std::vector<OverlayRow>& rows, const std::string& label) {
  for (const OverlayRow& row : rows) {
    if (row.label == label) return &row;
  }
  return nullptr;
}

TEST(Overlay, ShowsTheWindAndItsGustsXThenZDownPositive) {
  FlightSample s;
  s.wx_mps = -5.04;  // a headwind
  s.wz_mps = 0.36;   // blowing down
  s.gust_x_mps = 1.23;
  s.gust_z_mps = -0.42;  // an up-gust
  const std::vector<OverlayRow> rows = OverlayRows(s, "side");
  const OverlayRow* wind = Row(rows, "wind x, z (down +)");
  const OverlayRow* gust = Row(rows, "gust x, z (down +)");
  ASSERT_NE(wind, nullptr);
  ASSERT_NE(gust, nullptr);
  EXPECT_EQ(wind->first_value, "-5.0");
  EXPECT_EQ(wind->value, "+0.4 m/s");
  EXPECT_EQ(gust->first_value, "+1.2");
  EXPECT_EQ(gust->value, "-0.4 m/s");
  // Below the aircraft's own velocities, whose signs they share.
  EXPECT_EQ(wind - rows.data(), (Row(rows, "Vz (descent +)") - rows.data()) + 1);
  EXPECT_EQ(gust, wind + 1);
  EXPECT_EQ(Row(rows, "Vx")->first_value, "");  // one reading on the other lines
}

TEST(Overlay, ALogWithoutTheWindHasNoWindLines) {
  const FlightSample old;  // the wind NaN, as read from a log without its columns
  const std::vector<OverlayRow> rows = OverlayRows(old, "chase");
  EXPECT_EQ(rows.size(), 10u);
  EXPECT_EQ(Row(rows, "wind x, z (down +)"), nullptr);
  EXPECT_EQ(Row(rows, "gust x, z (down +)"), nullptr);
  EXPECT_EQ(rows.back().value, "chase");
  FlightSample calm;
  calm.gust_x_mps = calm.gust_z_mps = -0.01;  // calm, logged: shown, without a minus sign
  const std::vector<OverlayRow> calm_rows = OverlayRows(calm, "chase");
  const OverlayRow* gust = Row(calm_rows, "gust x, z (down +)");
  ASSERT_NE(gust, nullptr);
  EXPECT_EQ(gust->first_value, "+0.0");
}

TEST(Progress, ReportsFramesRateAndTimeLeft) {
  EXPECT_EQ(Progress::Format(100, 400, 10.0, false), "100/400 frames  10.0 fps  ETA 0:30");
  const std::string bar = Progress::Format(200, 400, 10.0, true);
  EXPECT_EQ(bar.substr(0, 32), "[###############...............]");
}

TEST(Font, LaysOutGreekAndDegreeSigns) {
  const Font font(DefaultFontFile(), 20.0f);
  std::vector<GlyphQuad> quads;
  const float end = font.Layout("\u03B8 = 3.0\u00B0", 0.0f, 20.0f, &quads);
  EXPECT_EQ(quads.size(), 6u);  // spaces have no quad
  EXPECT_GT(end, 40.0f);
  EXPECT_THROW(Font("/no/such/font.ttf", 20.0f), Error);
}

TEST(Overlay, MarksAFlightOutsideTheTablesInTheirUnits) {
  FlightSample s;  // a log without the columns: no mark
  EXPECT_EQ(OutsideTablesText(s), "");
  s.vx_air_mps = -5.1444;  // 10 kt behind the speed table's 0 kt
  s.vx_beyond_table_mps = -5.1444;
  s.vz_air_mps = 3.0;
  s.vz_beyond_table_mps = 0.0;
  EXPECT_EQ(OutsideTablesText(s), "outside tables: Vx -10 kt < 0 kt");
  s.vz_air_mps = 10.16;  // 2000 ft/min against the tables' 1500
  s.vz_beyond_table_mps = 10.16 - 7.62;
  EXPECT_EQ(OutsideTablesText(s), "outside tables: Vx -10 kt < 0 kt, Vz 2000 ft/min > 1500 ft/min");
  // A hover's drift of cm/s behind 0 kt is no excursion.
  s.vx_air_mps = s.vx_beyond_table_mps = -0.08;
  s.vz_air_mps = 0.3;
  s.vz_beyond_table_mps = 0;
  EXPECT_EQ(OutsideTablesText(s), "");
}

}  // namespace
}  // namespace vtol::render
