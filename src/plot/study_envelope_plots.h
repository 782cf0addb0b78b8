// A study's envelope: where its cases flew against range, from envelope.csv's percentiles of
// the errors to the nominal at each range station.
//
// Files (each as .png and .svg), in the study directory:
//   envelope         altitude, V_x and V_z against range: the nominal, and the nominal plus
//                    the cases' p0.1..p99.9 and p5..p95 bands and p50 of the error
//   envelope_errors  the errors themselves (h - h_n, V_x - V_xn, V_z - V_zn), where the
//                    guidance taking out the initial errors shows
#pragma once

#include <optional>

#include "plot/figure.h"
#include "plot/study_files.h"

namespace vtol::plot {

// What the bands are drawn about: the nominal (absolute values) or zero (the errors).
enum class EnvelopeAbout { kNominal, kZero };

// Three stacked panels against range; none without envelope.csv or a station any case
// reached.
std::optional<Figure> EnvelopeFigure(const StudyFiles& study, EnvelopeAbout about);

}  // namespace vtol::plot
