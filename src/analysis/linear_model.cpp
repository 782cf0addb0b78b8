#include "analysis/linear_model.h"

#include <cmath>

#include "sim/flight_rates.h"

namespace vtol::analysis {
namespace {

struct Evaluation {
  Eigen::VectorXd rates;    // of the model's states
  Eigen::VectorXd outputs;  // the FCS's value of each input
};

double Step(double value) {
  return kRelativeStep * (1 + std::abs(value));
}

}  // namespace

LinearModel Linearize(const Flight& flight, const OperatingPoint& point,
                      const std::vector<StateVar>& states, const std::vector<Control>& inputs) {
  const FullState x0 = Pack(point.kin, point.state.fcs);
  // The inputs are flown from the controls the FCS gives at the point (its trim ones).
  const sim::StepSignals s0 =
      sim::EvaluateSignals(flight.model, flight.scene, flight.guidance, point.kin, point.state);
  auto control = [&](const fcs::FcsOutput& c, Control which) {
    return which == Control::kDe ? c.de_cm : c.dc_cm;
  };
  std::vector<double> u0;
  for (Control c : inputs) u0.push_back(control(s0.controls, c));

  auto evaluate = [&](const FullState& x, const std::vector<double>& u) {
    plant::Kinematics kin;
    sim::SimState state = point.state;
    Unpack(x, kin, state.fcs);
    sim::ControlOverride flown;
    for (std::size_t j = 0; j < inputs.size(); ++j) {
      (inputs[j] == Control::kDe ? flown.de_cm : flown.dc_cm) = u[j];
    }
    const sim::FlightRates r =
        sim::ComputeFlightRates(flight.model, flight.scene, flight.guidance, kin, state, flown);
    FullState rates = Pack(r.kin, r.fcs);
    Evaluation e{Eigen::VectorXd(static_cast<Eigen::Index>(states.size())),
                 Eigen::VectorXd(static_cast<Eigen::Index>(inputs.size()))};
    for (std::size_t i = 0; i < states.size(); ++i) {
      e.rates[static_cast<Eigen::Index>(i)] = At(rates, states[i]);
    }
    for (std::size_t j = 0; j < inputs.size(); ++j) {
      e.outputs[static_cast<Eigen::Index>(j)] = control(r.signals.controls, inputs[j]);
    }
    return e;
  };

  const auto n = static_cast<Eigen::Index>(states.size());
  const auto m = static_cast<Eigen::Index>(inputs.size());
  LinearModel lin{states,
                  inputs,
                  Eigen::MatrixXd(n, n),
                  Eigen::MatrixXd(n, m),
                  Eigen::MatrixXd(m, n),
                  Eigen::MatrixXd(m, m)};
  for (Eigen::Index j = 0; j < n; ++j) {
    FullState plus = x0, minus = x0;
    const StateVar v = states[static_cast<std::size_t>(j)];
    const double h = Step(At(x0, v));
    At(plus, v) += h;
    At(minus, v) -= h;
    const Evaluation ep = evaluate(plus, u0), em = evaluate(minus, u0);
    lin.a.col(j) = (ep.rates - em.rates) / (2 * h);
    lin.c.col(j) = (ep.outputs - em.outputs) / (2 * h);
  }
  for (Eigen::Index j = 0; j < m; ++j) {
    std::vector<double> plus = u0, minus = u0;
    const double h = Step(u0[static_cast<std::size_t>(j)]);
    plus[static_cast<std::size_t>(j)] += h;
    minus[static_cast<std::size_t>(j)] -= h;
    const Evaluation ep = evaluate(x0, plus), em = evaluate(x0, minus);
    lin.b.col(j) = (ep.rates - em.rates) / (2 * h);
    lin.d.col(j) = (ep.outputs - em.outputs) / (2 * h);
  }
  return lin;
}

}  // namespace vtol::analysis
