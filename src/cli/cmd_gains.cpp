// vtolsim gains: the synthesized guidance gains (eqs. 14, 18-19) beside Table 3.
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/fixed_text.h"
#include "guidance/synthesis.h"
#include "io/vehicle_file.h"
#include "sim/guidance_setup.h"
#include "tables/breakpoints.h"

namespace vtol::cli {
namespace {

struct GainsOptions {
  std::string json_path;
  std::vector<double> at_m;
  DataOption data;
  OutputOptions output;
};

int Gains(const GainsOptions& o) {
  JsonFile json(o.json_path, o.output.policy());
  const sim::SimModel model = io::LoadDefaultModel(o.data.Resolve());
  const guidance::NominalTrajectory nominal;
  const double xi = nominal.params().start_x_m;
  const double xf = nominal.phases()[nominal.PhaseIndex("flare")].x0_m;
  const auto gains = sim::SynthesizeApproachGains(nominal, model.weights);
  std::vector<double> xs;
  for (const auto& p : model.schedule.points()) xs.push_back(p.x_m);
  for (double x : o.at_m) {
    if (x < xi || x > xf) {
      throw InputError(
          fmt::format("--at {} lies outside the synthesis range [{}, {}] m", x, xi, xf));
    }
    xs.push_back(x);
  }
  std::vector<double> grid;
  for (const auto& g : gains) grid.push_back(g.x_m);

  fmt::print(
      "Guidance gains for the approach to start-flare: Riccati eq. (14) from x_f = {} m,\n"
      "weights of Table 2 (dz_f {} m, dz_0 {:g} m, dVxc0 {} m/s, dVzc0 {} m/s)\n\n",
      xf, model.weights.dz_f_m, model.weights.dz_0_m, model.weights.dvxc_0_mps,
      model.weights.dvzc_0_mps);
  fmt::print("{:>8} | {:>12} {:>12} | {:>12} {:>12} | {:>8} {:>8}\n", "x [m]", "C_Vx [1/s]",
             "C_Vz [1/s]", "Table 3 C_Vx", "Table 3 C_Vz", "ratio x", "ratio z");
  nlohmann::json points = nlohmann::json::array();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const tables::Bracket b = tables::FindBracket(grid, xs[i]);
    const auto& lo = gains[b.lower];
    const auto& hi = gains[std::min(b.lower + 1, gains.size() - 1)];
    const double cvx = tables::Lerp(lo.cvx_per_s, hi.cvx_per_s, b.fraction);
    const double cvz = tables::Lerp(lo.cvz_per_s, hi.cvz_per_s, b.fraction);
    const bool stored = i < model.schedule.points().size();
    nlohmann::json point = {
        {"x_m", xs[i]}, {"c_vx_per_s", cvx}, {"c_vz_per_s", cvz}, {"table3", nullptr}};
    std::string table3 = fmt::format("{:>12} {:>12} | {:>8} {:>8}", "", "", "", "");
    if (stored) {
      const auto& p = model.schedule.points()[i];
      point["table3"] = {{"c_vx_per_s", p.cvx_per_s}, {"c_vz_per_s", p.cvz_per_s}};
      const std::string rx = p.cvx_per_s != 0 ? FixedText(cvx / p.cvx_per_s, 3) : "-";
      table3 = fmt::format("{:>12} {:>12} | {:>8} {:>8}", FixedText(p.cvx_per_s, 5),
                           FixedText(p.cvz_per_s, 5), rx, FixedText(cvz / p.cvz_per_s, 3));
    }
    // No "-0.00000" for a gain that rounds to zero (cli/fixed_text.h).
    fmt::print("{:>8} | {:>12} {:>12} | {}\n", FixedText(xs[i], 1), FixedText(cvx, 5),
               FixedText(cvz, 5), table3);
    points.push_back(point);
  }
  if (!o.json_path.empty()) fmt::print("\n");
  json.Write({{"points", points}});
  return kExitOk;
}

}  // namespace

void AddGainsCommand(CLI::App& app, int* exit_code) {
  auto opts = std::make_shared<GainsOptions>();
  CLI::App* cmd = app.add_subcommand(
      "gains",
      "Synthesize the approach guidance gains (Riccati eq. 14, gains eqs. 18-19) and print them "
      "at Table 3's ranges beside Table 3, and at any ranges asked for");
  cmd->add_option("--json", opts->json_path, "Also write the points as JSON to FILE");
  cmd->add_option("--at", opts->at_m, "More ranges [m], comma-separated, e.g. --at -3200,-1000")
      ->delimiter(',');
  opts->data.AddTo(cmd);
  opts->output.AddTo(cmd);
  cmd->callback([opts, exit_code] { *exit_code = Guarded([&] { return Gains(*opts); }); });
}

}  // namespace vtol::cli
