// vtolsim linearize: its outputs (the JSON's matrices and modes agree with each other, the
// plots), the trim point it is asked for, and bad options refused.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <complex>
#include <nlohmann/json.hpp>

#include "helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

Eigen::MatrixXd MatrixOf(const nlohmann::json& rows) {
  Eigen::MatrixXd m(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = 0; j < rows[i].size(); ++j) {
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j].get<double>();
    }
  }
  return m;
}

// Every mode listed is an eigenvalue of the listed state matrix, and every eigenvalue is
// listed (a complex pair once).
void ExpectModesAreTheEigenvalues(const nlohmann::json& system, const std::string& name) {
  const Eigen::VectorXcd eig = MatrixOf(system["a"]).eigenvalues();
  std::size_t listed = 0;
  for (const auto& mode : system["modes"]) {
    const std::complex<double> l(mode["re_per_s"].get<double>(), mode["im_radps"].get<double>());
    double nearest = 1e300;
    for (const auto& e : eig) nearest = std::min(nearest, std::abs(e - l));
    EXPECT_LT(nearest, 1e-9) << name << ": mode " << mode["name"] << " " << l;
    EXPECT_NEAR(mode["wn_radps"].get<double>(), std::abs(l), 1e-12) << name;
    listed += l.imag() > 0 ? 2 : 1;
  }
  EXPECT_EQ(listed, static_cast<std::size_t>(eig.size())) << name;
}

TEST(LinearizeCli, WritesTheJsonAndThePlotsAtTheApproachStart) {
  TempDir tmp;
  const fs::path out = tmp.path() / "lin", json = tmp.path() / "copy.json";
  const auto r = RunVtolsim("linearize --out " + out.string() + " --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"linearization.json", "bode_vx.png", "bode_vx.svg", "bode_vz.png",
                           "bode_vz.svg", "root_locus.png", "root_locus.svg"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  EXPECT_EQ(ReadFile(json), ReadFile(out / "linearization.json"));
  const auto j = nlohmann::json::parse(ReadFile(json));
  // The report's approach start: 25 m/s level at x = -3500 m, 250 m up, on the nominal.
  EXPECT_EQ(j["point"]["x_m"], -3500.0);
  EXPECT_EQ(j["point"]["z_m"], -250.0);
  EXPECT_EQ(j["point"]["vx_mps"], 25.0);
  EXPECT_EQ(j["point"]["vz_mps"], 0.0);
  EXPECT_TRUE(j["point"]["on_nominal"].get<bool>());
  EXPECT_TRUE(j["point"]["on_descent_breakpoint"].get<bool>());  // level: 0 ft/min
  std::vector<std::string> states;
  for (const auto& s : j["airframe"]["states"]) states.push_back(s["name"]);
  EXPECT_EQ(states, (std::vector<std::string>{"vx_mps", "vz_mps", "theta_rad", "q_radps"}));
  EXPECT_EQ(j["airframe"]["b"].size(), 4u);
  EXPECT_EQ(j["airframe"]["b"][0].size(), 2u);
  for (const char* system : {"airframe", "fcs_loop", "guidance_loop"}) {
    ExpectModesAreTheEigenvalues(j[system], system);
  }
  EXPECT_EQ(j["loops"]["vx"]["broken_at"], "de_cm");
  EXPECT_EQ(j["loops"]["vz"]["broken_at"], "dc_cm");
  EXPECT_TRUE(j["loops"]["vz"]["phase_margin"]["deg"].is_number());
  ASSERT_EQ(j["stations"].size(), 30u);
  EXPECT_EQ(j["stations"][0]["x_m"], -3500.0);
  EXPECT_EQ(j["stations"][29]["x_m"], -600.0);  // Table 3's last range, start-flare
  for (const char* printed : {"phugoid", "pitch divergence", "gain margin", "phase margin"}) {
    EXPECT_NE(r.output.find(printed), std::string::npos) << printed << "\n" << r.output;
  }
}

TEST(LinearizeCli, ATrimOfTheTablesHasNoGuidanceLoop) {
  TempDir tmp;
  const fs::path json = tmp.path() / "lin.json";
  const auto r = RunVtolsim("linearize --kts 60 --fpm -1000 --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ReadFile(json));
  EXPECT_NEAR(j["point"]["vx_kts"].get<double>(), 60, 1e-9);
  EXPECT_NEAR(j["point"]["rate_of_descent_fpm"].get<double>(), 1000, 1e-9);  // --fpm climbs
  EXPECT_FALSE(j["point"]["on_nominal"].get<bool>());
  EXPECT_TRUE(j["guidance_loop"].is_null());
  EXPECT_TRUE(j["point"]["on_speed_breakpoint"].get<bool>());
  EXPECT_FALSE(j["point"]["on_descent_breakpoint"].get<bool>());
}

TEST(LinearizeCli, SaysWhatOfTheSceneItLeavesOut) {
  const auto r = RunVtolsim("linearize " + ScenePath("run19-tailwind10.toml") + " --at-x -2000");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("leaves out the steady wind"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("x = -2000.0 m"), std::string::npos) << r.output;
}

TEST(LinearizeCli, BadOptionsExitTwoWithAMessage) {
  const std::pair<std::string, const char*> cases[] = {
      {"linearize --kts 40 --at-x -3000", "either"},
      {"linearize --fpm 500", "--fpm needs --kts"},
      {"linearize --at-x 100", "outside the approach"},
      {"linearize --kts 200", "outside the tables' speeds"},
      {"linearize --kts 40 --fpm 2000", "outside the tables' rates of climb"},
      {"linearize --stations 1", "--stations"},
      {"linearize --set nominal.nonsense=1", "nonsense"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunVtolsim(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
  const auto help = RunVtolsim("linearize --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--at-x"), std::string::npos);
}

}  // namespace
}  // namespace vtol::test
