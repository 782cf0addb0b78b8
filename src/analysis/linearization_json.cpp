#include "analysis/linearization_json.h"

#include <cmath>

#include "base/units.h"

namespace vtol::analysis {
namespace {

using nlohmann::json;

json Number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

json Matrix(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

template <typename Var>
json Variables(const std::vector<Var>& vars) {
  json list = json::array();
  for (Var v : vars) {
    list.push_back({{"name", Info(v).name}, {"unit", Info(v).unit}, {"symbol", Info(v).symbol}});
  }
  return list;
}

json ModesJson(const std::vector<Mode>& modes) {
  json list = json::array();
  for (const Mode& m : modes) {
    list.push_back({{"name", m.name},
                    {"re_per_s", m.eigenvalue.real()},
                    {"im_radps", m.eigenvalue.imag()},
                    {"wn_radps", m.wn_radps},
                    {"zeta", Number(m.zeta)},
                    {"participation", m.participation}});
  }
  return list;
}

json ModelJson(const LinearModel& m) {
  json j = {{"states", Variables(m.states)}, {"a", Matrix(m.a)}};
  if (!m.inputs.empty()) {
    j["inputs"] = Variables(m.inputs);
    j["b"] = Matrix(m.b);
  }
  return j;
}

json SystemJson(const LinearSystem& s) {
  json j = ModelJson(s.model);
  j["modes"] = ModesJson(s.modes);
  return j;
}

json CrossoverJson(const std::optional<Crossover>& c, const char* margin) {
  if (!c) return {{margin, nullptr}, {"w_radps", nullptr}};
  return {{margin, c->margin}, {"w_radps", c->w_radps}};
}

json LoopJson(const LoopAnalysis& loop) {
  json j = ModelJson(loop.model);
  j["outputs"] = json::array({{{"name", std::string(Info(loop.broken_at).name) + "_fcs"},
                               {"unit", Info(loop.broken_at).unit}}});
  j["c"] = Matrix(loop.model.c);
  j["d"] = Matrix(loop.model.d);
  j["broken_at"] = Info(loop.broken_at).name;
  j["gain_margin"] = CrossoverJson(loop.margins.gain_margin(), "db");
  j["phase_margin"] = CrossoverJson(loop.margins.phase_margin(), "deg");
  json phase = json::array(), gain = json::array();
  for (const Crossover& c : loop.margins.phase_crossovers) {
    phase.push_back({{"w_radps", c.w_radps}, {"gain_margin_db", c.margin}});
  }
  for (const Crossover& c : loop.margins.gain_crossovers) {
    gain.push_back({{"w_radps", c.w_radps}, {"phase_margin_deg", c.margin}});
  }
  j["phase_crossovers"] = phase;
  j["gain_crossovers"] = gain;
  j["open_loop_unstable_poles"] = loop.margins.unstable_open_loop_poles;
  return j;
}

}  // namespace

json LinearizationJson(const Linearization& lin, const std::vector<Station>& stations) {
  const OperatingPoint& p = lin.point;
  const tables::TrimPoint& t = p.trim.trim;
  json point = {{"x_m", p.kin.x_m},
                {"z_m", p.kin.z_m},
                {"vx_mps", p.kin.vx_mps},
                {"vz_mps", p.kin.vz_mps},
                {"vx_kts", p.kin.vx_mps / units::kMpsPerKnot},
                {"rate_of_descent_fpm", p.kin.vz_mps / units::kMpsPerFpm},
                {"theta_o_deg", t.theta_o_rad * units::kDegPerRad},
                {"de_o_cm", t.de_o_cm},
                {"dc_o_cm", t.dc_o_cm},
                {"mass_kg", p.state.mass_kg},
                {"on_nominal", p.nominal_x_m.has_value()},
                {"outside_tables", p.trim.outside},
                {"on_speed_breakpoint", p.on_speed_breakpoint},
                {"on_descent_breakpoint", p.on_descent_breakpoint}};
  json j = {{"point", point},
            {"airframe", SystemJson(lin.airframe)},
            {"fcs_loop", SystemJson(lin.fcs_loop)},
            {"guidance_loop", lin.guidance_loop ? SystemJson(*lin.guidance_loop) : json(nullptr)},
            {"loops", {{"vx", LoopJson(lin.vx_loop)}, {"vz", LoopJson(lin.vz_loop)}}}};
  json list = json::array();
  for (const Station& s : stations) {
    list.push_back({{"x_m", s.x_m},
                    {"fcs_loop", ModesJson(s.fcs_loop)},
                    {"guidance_loop", ModesJson(s.guidance_loop)}});
  }
  j["stations"] = list;
  return j;
}

}  // namespace vtol::analysis
