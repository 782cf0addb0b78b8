// The modes of a linear model: its eigenvalues with natural frequency and damping ratio, the
// share each state has in each (participation factors), and a name where one fits.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "analysis/linear_model.h"

namespace vtol::analysis {

struct Mode {
  std::complex<double> eigenvalue;  // 1/s; of a complex pair the one with Im > 0
  double wn_radps = 0;              // |eigenvalue|
  double zeta = 0;  // -Re / |eigenvalue|: +-1 for a real mode; NaN for a neutral one
  // Per state of the model: |v_k w_k| of the right and left eigenvectors (normalized so
  // that w v = 1), scaled to sum to 1. Unlike the eigenvector itself it does not depend on
  // the states' units.
  std::vector<double> participation;
  std::string name;  // "phugoid", "heave subsidence", ...: ModeName
  bool oscillatory() const { return eigenvalue.imag() > 0; }
};

// One Mode per real eigenvalue and per complex pair, slowest (smallest wn) first.
std::vector<Mode> ComputeModes(const LinearModel& m);

// The name of a mode by the motions that share most of it (docs/LINEARIZE.md): heave (z,
// V_z), speed (V_x), pitch (theta, q), range (x) and each FCS integrator. Of the bare
// airframe, an oscillation with speed among its first two is the phugoid, one led by pitch
// the short period; the rest are "<first> subsidence" (or divergence, or oscillation)
// "(with <second>)".
std::string ModeName(const std::vector<StateVar>& states, const Mode& mode);

}  // namespace vtol::analysis
