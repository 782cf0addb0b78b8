// StripChart: the inset plot of altitude against range, flown (up to the current time)
// over the nominal path, so that a viewer sees the tracking error as it develops.
#pragma once

#include <vector>

#include "render/flight_log.h"
#include "render/overlay_painter.h"

namespace vtol::render {

struct PixelRect {
  float x0, y0, x1, y1;  // y down
};

class StripChart {
 public:
  // Built once per log: the series are thinned to a few hundred points and the axes
  // fitted to the flight's extent (x from its start to its end, h from 0 up).
  explicit StripChart(const FlightLog& log);

  void Draw(OverlayPainter* painter, const PixelRect& area, const FlightSample& now) const;

  float x_min_m() const { return x_min_m_; }
  float x_max_m() const { return x_max_m_; }
  float h_max_m() const { return h_max_m_; }

 private:
  struct Point {
    float x_m, h_m;
    double t_s;
  };
  std::vector<Point> flown_;
  std::vector<Point> nominal_;
  float x_min_m_ = 0.0f, x_max_m_ = 1.0f, h_max_m_ = 1.0f;
  float x_step_m_ = 1.0f, h_step_m_ = 1.0f;  // tick spacing
};

// A "nice" tick spacing (1, 2 or 5 times a power of ten) giving about `ticks` intervals.
float NiceStep(float span, int ticks);

}  // namespace vtol::render
