#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "render/error.h"
#include "render/frame_times.h"
#include "synthetic_log.h"

namespace vtol::render {
namespace {

FlightLog Straight(double t_end_s) {
  FlightLog log;
  for (double t = 0.0; t <= t_end_s + 1e-9; t += 0.1) {
    log.t_s.push_back(t);
    log.x_m.push_back(-100.0 + 25.0 * t);
    log.h_m.push_back(30.0);
    log.theta_deg.push_back(0.0);
  }
  for (auto* v : {&log.vx_mps, &log.vz_mps, &log.de_cm, &log.dc_cm, &log.hn_m}) {
    v->assign(log.size(), 0.0);
  }
  return log;
}

TEST(FrameTimes, ThreeSecondsAtThirtyFpsIsNinetyFramesAtExactTimes) {
  const FrameSchedule s = ScheduleFrames(Straight(3.0), 30.0, std::nullopt, std::nullopt);
  EXPECT_EQ(s.frame_count, 90);
  EXPECT_DOUBLE_EQ(s.TimeOf(0), 0.0);
  EXPECT_DOUBLE_EQ(s.TimeOf(45), 1.5);
}

TEST(FrameTimes, StartAndEndXSelectTheWindow) {
  const FlightLog log = Straight(4.0);
  EXPECT_NEAR(TimeAtX(log, -50.0), 2.0, 1e-9);
  EXPECT_NEAR(TimeAtX(log, -48.75), 2.05, 1e-9);  // between rows
  const FrameSchedule s = ScheduleFrames(log, 25.0, -75.0, -25.0);
  EXPECT_NEAR(s.start_s, 1.0, 1e-9);
  EXPECT_EQ(s.frame_count, 50);
}

TEST(FrameTimes, RejectsWindowsTheFlightNeverReaches) {
  const FlightLog log = Straight(2.0);
  EXPECT_THROW(TimeAtX(log, 10.0), Error);
  EXPECT_THROW(ScheduleFrames(log, 0.0, std::nullopt, std::nullopt), Error);
  EXPECT_THROW(ScheduleFrames(log, 30.0, -50.0, -90.0), Error);
}

// A segment by time: the frames of seconds of flight, whatever the range flown then.
TEST(FrameTimes, StartAndEndTSelectTheWindowByTime) {
  const FlightLog log = Straight(4.0);
  for (const auto& [start_s, end_s, fps] : {std::tuple(0.5, 3.25, 30.0), std::tuple(1.0, 1.0, 24.0),
                                            std::tuple(0.0, 3.9, 7.0), std::tuple(2.0, 3.7, 0.1)}) {
    FrameSegment segment;
    segment.start_t_s = start_s;
    segment.end_t_s = end_s;
    const FrameSchedule s = ScheduleFrames(log, fps, segment);
    const auto expected = static_cast<int64_t>(std::round((end_s - start_s) * fps));
    EXPECT_EQ(s.frame_count, std::max<int64_t>(1, expected)) << start_s << " " << end_s;
    EXPECT_DOUBLE_EQ(s.TimeOf(0), start_s);
    EXPECT_DOUBLE_EQ(s.TimeOf(1), start_s + 1.0 / fps);
  }
  // A start alone runs to the log's end; an end alone from its start.
  FrameSegment from;
  from.start_t_s = 3.0;
  EXPECT_EQ(ScheduleFrames(log, 10.0, from).frame_count, 10);
  FrameSegment until;
  until.end_t_s = 0.5;
  EXPECT_EQ(ScheduleFrames(log, 10.0, until).frame_count, 5);
  EXPECT_DOUBLE_EQ(ScheduleFrames(log, 10.0, until).start_s, 0.0);
}

TEST(FrameTimes, RefusesBothKindsOfSegmentAndTimesOutsideTheLog) {
  const FlightLog log = Straight(4.0);
  FrameSegment both;
  both.start_x_m = -75.0;
  both.end_t_s = 3.0;
  EXPECT_THROW(CheckSegment(both), Error);
  EXPECT_THROW(ScheduleFrames(log, 30.0, both), Error);
  for (const auto& [start_s, end_s] :
       {std::pair(-1.0, 2.0), std::pair(1.0, 4.5), std::pair(3.0, 2.0)}) {
    FrameSegment segment;
    segment.start_t_s = start_s;
    segment.end_t_s = end_s;
    EXPECT_THROW(ScheduleFrames(log, 30.0, segment), Error) << start_s << " " << end_s;
  }
}

TEST(FrameTimes, SyntheticApproachEndsAtStartOfFlare) {
  const FlightLog log = MakeSyntheticApproach(-600.0, 0.05);
  EXPECT_NEAR(log.x_m.front(), -3500.0, 1e-9);
  EXPECT_NEAR(log.x_m.back(), -600.0, 1.5);
  EXPECT_NEAR(log.hn_m.back(), 30.0, 0.5);
  EXPECT_NEAR(log.t_s.back(), 116.0, 0.1);  // 2900 m at 25 m/s
}

}  // namespace
}  // namespace vtol::render
