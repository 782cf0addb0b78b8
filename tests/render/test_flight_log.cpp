#include <gtest/gtest.h>

#include <cmath>

#include "render/error.h"
#include "render/flight_log.h"
#include "test_util.h"

namespace vtol::render {
namespace {

using testing::ScratchDir;
using testing::WriteText;

// The thrown message, or "" when nothing is thrown.
std::string ErrorOf(const std::filesystem::path& path) {
  try {
    ReadFlightLog(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(FlightLog, ReadsColumnsByNameIgnoringUnknownOnes) {
  ScratchDir dir;
  // Columns out of the contract's order, plus ones the renderer does not know (numbers, as
  // every column but the phase is: base/log_reader.h).
  WriteText(dir / "log.csv",
            "mass_kg,x_m,t_s,extra,theta_deg,h_m,vz_mps,hn_m,vx_mps,de_cm,dc_cm\n"
            "8600,-3500,0,7,1.5,250,0,250,25,0.1,-0.2\n"
            "8600,-3499,0.04,8,1.6,249.5,2.5e0,249.9,25,0.2,-0.3\n");
  const FlightLog log = ReadFlightLog(dir.path());  // a run directory
  ASSERT_EQ(log.size(), 2u);
  EXPECT_DOUBLE_EQ(log.x_m[1], -3499.0);
  EXPECT_DOUBLE_EQ(log.t_s[1], 0.04);
  EXPECT_DOUBLE_EQ(log.h_m[1], 249.5);
  EXPECT_DOUBLE_EQ(log.vz_mps[1], 2.5);
  EXPECT_DOUBLE_EQ(log.hn_m[0], 250.0);
  EXPECT_TRUE(log.phase.empty());
}

TEST(FlightLog, AltitudeFromZWhenHIsAbsentAndMissingOptionalsAreNaN) {
  ScratchDir dir;
  WriteText(dir / "a.csv", "t_s,x_m,z_m,theta_deg\n0,-100,-30,2\n1,-75,-28,2\n");
  const FlightLog log = ReadFlightLog(dir / "a.csv");
  EXPECT_DOUBLE_EQ(log.h_m[0], 30.0);
  EXPECT_TRUE(std::isnan(log.vx_mps[0]));
  EXPECT_TRUE(std::isnan(log.hn_m[1]));
}

TEST(FlightLog, ReadsTheWindWhenTheLogHasIt) {
  ScratchDir dir;
  WriteText(dir / "log.csv",
            "t_s,x_m,h_m,theta_deg,wx_mps,wz_mps,gust_x_mps,gust_z_mps,windsock_wx_mps\n"
            "0,-100,30,2,-5.5,0.25,-0.5,0.25,-5\n"
            "1,-75,28,2,-3.5,-0.75,1.5,-0.75,-5\n");
  const FlightLog log = ReadFlightLog(dir / "log.csv");
  EXPECT_DOUBLE_EQ(log.wx_mps[0], -5.5);
  EXPECT_DOUBLE_EQ(log.wz_mps[1], -0.75);
  EXPECT_DOUBLE_EQ(log.gust_x_mps[1], 1.5);
  EXPECT_DOUBLE_EQ(log.gust_z_mps[0], 0.25);
  EXPECT_DOUBLE_EQ(log.windsock_wx_mps[1], -5.0);
  const FlightSample mid = SampleAt(log, 0.5);
  EXPECT_DOUBLE_EQ(mid.wx_mps, -4.5);
  EXPECT_DOUBLE_EQ(mid.wz_mps, -0.25);
  EXPECT_DOUBLE_EQ(mid.gust_x_mps, 0.5);
  EXPECT_DOUBLE_EQ(mid.gust_z_mps, -0.25);
  EXPECT_DOUBLE_EQ(mid.windsock_wx_mps, -5.0);
}

// Logs from before vtolsim logged the wind: no wind, not a calm one made up.
TEST(FlightLog, ALogWithoutTheWindHasNone) {
  ScratchDir dir;
  WriteText(dir / "old.csv", "t_s,x_m,h_m,theta_deg\n0,-100,30,2\n1,-75,28,2\n");
  const FlightLog log = ReadFlightLog(dir / "old.csv");
  ASSERT_EQ(log.windsock_wx_mps.size(), 2u);
  EXPECT_TRUE(std::isnan(log.wx_mps[0]));
  EXPECT_TRUE(std::isnan(log.gust_z_mps[1]));
  const FlightSample s = SampleAt(log, 0.5);
  for (const double v : {s.wx_mps, s.wz_mps, s.gust_x_mps, s.gust_z_mps, s.windsock_wx_mps}) {
    EXPECT_TRUE(std::isnan(v)) << v;
  }
  EXPECT_TRUE(std::isnan(FlightSample{}.windsock_wx_mps));
}

// A log filled in memory by a caller that knows nothing of the wind may leave it empty; a
// wind channel of the wrong length is still an error.
TEST(FlightLog, InMemoryLogsMayLeaveTheWindOut) {
  FlightLog log;
  log.t_s = {0.0, 1.0};
  log.x_m = {-100.0, -75.0};
  log.h_m = {30.0, 28.0};
  log.theta_deg = log.vx_mps = log.vz_mps = log.de_cm = log.dc_cm = log.hn_m = {1.0, 2.0};
  EXPECT_NO_THROW(ValidateFlightLog(log));
  EXPECT_TRUE(std::isnan(SampleAt(log, 0.5).gust_x_mps));
  log.gust_x_mps = {1.0};
  try {
    ValidateFlightLog(log);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'gust_x_mps' has 1 rows"), std::string::npos) << e.what();
  }
}

TEST(FlightLog, RejectsCorruptFilesNamingLineAndColumn) {
  ScratchDir dir;
  const std::string missing = ErrorOf(dir / "missing.csv");
  EXPECT_NE(missing.find("missing.csv: cannot open the run log (No such file"), std::string::npos)
      << missing;

  WriteText(dir / "no_x.csv", "t_s,h_m,theta_deg\n0,1,2\n1,1,2\n");
  EXPECT_NE(ErrorOf(dir / "no_x.csv").find("missing required column 'x_m'"), std::string::npos);

  WriteText(dir / "bad_number.csv", "t_s,x_m,h_m,theta_deg\n0,-10,5,1\n0.1,-9,abc,1\n");
  const std::string bad = ErrorOf(dir / "bad_number.csv");
  EXPECT_NE(bad.find("bad_number.csv:3"), std::string::npos) << bad;
  EXPECT_NE(bad.find("column 'h_m': 'abc' is not a finite number"), std::string::npos) << bad;

  WriteText(dir / "short_row.csv", "t_s,x_m,h_m,theta_deg\n0,-10,5,1\n0.1,-9\n");
  EXPECT_NE(ErrorOf(dir / "short_row.csv").find(":3: expected 4 fields, found 2"),
            std::string::npos);

  WriteText(dir / "nan.csv", "t_s,x_m,h_m,theta_deg\n0,-10,5,1\n0.1,nan,5,1\n");
  EXPECT_NE(ErrorOf(dir / "nan.csv").find("not a finite number"), std::string::npos);

  WriteText(dir / "time.csv", "t_s,x_m,h_m,theta_deg\n0,-10,5,1\n0,-9,5,1\n");
  EXPECT_NE(ErrorOf(dir / "time.csv").find("time.csv:3: t_s = 0 does not come after"),
            std::string::npos);

  WriteText(dir / "text.csv", "t_s,x_m,h_m,theta_deg,note\n0,-10,5,1,a\n0.1,-9,5,1,b\n");
  EXPECT_NE(ErrorOf(dir / "text.csv").find("text.csv:2: column 'note': 'a' is not a finite"),
            std::string::npos);

  WriteText(dir / "one_row.csv", "t_s,x_m,h_m,theta_deg\n0,-10,5,1\n");
  EXPECT_NE(ErrorOf(dir / "one_row.csv").find("at least two data rows"), std::string::npos);

  WriteText(dir / "binary.csv", std::string("\x7f\x45\x4c\x46\x00\x01", 6));
  EXPECT_NE(ErrorOf(dir / "binary.csv").find("the header has no column 't_s'"), std::string::npos);
}

TEST(FlightLog, SamplesInterpolateBetweenRowsAndClampAtTheEnds) {
  FlightLog log;
  log.t_s = {0.0, 1.0, 2.0};
  log.x_m = {-100.0, -75.0, -50.0};
  log.h_m = {30.0, 28.0, 24.0};
  log.theta_deg = {0.0, 2.0, 4.0};
  log.vx_mps = log.vz_mps = log.de_cm = log.dc_cm = log.hn_m = {1.0, 2.0, 3.0};
  const FlightSample mid = SampleAt(log, 1.25);
  EXPECT_DOUBLE_EQ(mid.x_m, -68.75);
  EXPECT_DOUBLE_EQ(mid.h_m, 27.0);
  EXPECT_DOUBLE_EQ(mid.theta_deg, 2.5);
  EXPECT_DOUBLE_EQ(SampleAt(log, -5.0).x_m, -100.0);
  EXPECT_DOUBLE_EQ(SampleAt(log, 9.0).h_m, 24.0);
  // No phase column, no phase: the renderer does not guess one approach's segments from x.
  EXPECT_EQ(mid.phase, "");
  log.phase = {"a", "b", "c"};
  EXPECT_EQ(SampleAt(log, 1.25).phase, "b");
}

TEST(FlightLog, ReadsThePhaseColumnAsText) {
  ScratchDir dir;
  WriteText(dir / "log.csv",
            "t_s,x_m,h_m,theta_deg,phase\n0,-700,40,2,glide\n1,-600,30,2,flare\n"
            "2,-500,25,3,\"on-ground\"\n");
  const FlightLog log = ReadFlightLog(dir / "log.csv");
  EXPECT_EQ(log.phase, (std::vector<std::string>{"glide", "flare", "on-ground"}));
  EXPECT_EQ(SampleAt(log, 0.5).phase, "glide");
  EXPECT_EQ(SampleAt(log, 9.0).phase, "on-ground");
}

}  // namespace
}  // namespace vtol::render
