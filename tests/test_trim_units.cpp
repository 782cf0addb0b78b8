// vtolsim trim in the scenes' units (--vx, --vz, --si): the same trim as in the report's, its
// numbers Table B-V's conversions of the report-unit ones (base/units.h), V_z positive
// descending as in a scene and the log.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "base/units.h"
#include "helpers.h"

namespace vtol::test {
namespace {

std::string Fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

nlohmann::json TrimJson(const TempDir& tmp, const std::string& args, const char* name,
                        std::string* output = nullptr) {
  const auto file = tmp.path() / name;
  const auto r = RunVtolsim("trim " + args + " --json " + file.string());
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
  if (output) *output = r.output;
  return nlohmann::json::parse(ReadFile(file));
}

TEST(TrimUnits, TheScenesUnitsAreTheReportsConverted) {
  TempDir tmp;
  const double kts = 40, climb_fpm = 500;
  const nlohmann::json report = TrimJson(tmp, "--kts 40 --fpm 500", "report.json");
  const auto& condition = report["condition"];
  EXPECT_DOUBLE_EQ(condition["vx_mps"].get<double>(), kts * units::kMpsPerKnot);
  // Climbing is a negative V_z: a scene's and the log's V_z is positive descending.
  EXPECT_DOUBLE_EQ(condition["vz_mps"].get<double>(), -climb_fpm * units::kMpsPerFpm);
  EXPECT_LT(condition["vz_mps"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(report["analytic"]["dc_cm"].get<double>(),
                   report["analytic"]["dc_in"].get<double>() * units::kCmPerInch);
  for (const char* control : {"dc", "de"}) {
    EXPECT_DOUBLE_EQ(
        report["tables"][std::string(control) + "_cm"].get<double>(),
        report["tables"][std::string(control) + "_in"].get<double>() * units::kCmPerInch)
        << control;
  }

  // The same condition given in m/s is the same trim, and --si prints it in cm.
  std::string printed;
  const nlohmann::json si =
      TrimJson(tmp,
               std::string("--si --vx ") + Fixed(kts * units::kMpsPerKnot, 12) + " --vz " +
                   Fixed(-climb_fpm * units::kMpsPerFpm, 12),
               "si.json", &printed);
  EXPECT_NEAR(si["condition"]["v_horizontal_kts"].get<double>(), kts, 1e-9);
  EXPECT_NEAR(si["condition"]["climb_fpm"].get<double>(), climb_fpm, 1e-9);
  EXPECT_NEAR(si["analytic"]["dc_in"].get<double>(), report["analytic"]["dc_in"].get<double>(),
              1e-9);
  const double dc_cm = report["analytic"]["dc_in"].get<double>() * units::kCmPerInch;
  const double tables_dc_cm = report["tables"]["dc_in"].get<double>() * units::kCmPerInch;
  const double de_cm = report["tables"]["de_in"].get<double>() * units::kCmPerInch;
  EXPECT_NE(printed.find("collective dc [cm]"), std::string::npos) << printed;
  EXPECT_EQ(printed.find("[in]"), std::string::npos) << printed;
  for (const double cm : {dc_cm, tables_dc_cm, de_cm}) {
    EXPECT_NE(printed.find(std::string(" ") + Fixed(cm, 3)), std::string::npos) << cm << "\n"
                                                                                << printed;
  }
  EXPECT_NE(printed.find(std::string("V_x ") + Fixed(kts * units::kMpsPerKnot, 3) + " m/s, V_z " +
                         Fixed(-climb_fpm * units::kMpsPerFpm, 3) + " m/s (positive descending)"),
            std::string::npos)
      << printed;
}

TEST(TrimUnits, TableA1InTheScenesUnits) {
  TempDir tmp;
  std::string printed;
  const nlohmann::json j = TrimJson(tmp, "--table-a1 --si", "a1.json", &printed);
  ASSERT_EQ(j["rows"].size(), 7u);
  for (const auto& row : j["rows"]) {
    const double vx_mps = row["v_horizontal_kts"].get<double>() * units::kMpsPerKnot;
    const double vz_mps = -row["climb_fpm"].get<double>() * units::kMpsPerFpm + 0.0;  // not -0
    EXPECT_DOUBLE_EQ(row["vx_mps"].get<double>(), vx_mps);
    EXPECT_DOUBLE_EQ(row["vz_mps"].get<double>(), vz_mps);
    // Each row starts with its V_x and V_z and gives Vertol's collective in cm.
    char condition[64];
    std::snprintf(condition, sizeof condition, "\n%5.2f %+6.2f |", vx_mps, vz_mps);
    const size_t at = printed.find(condition);
    ASSERT_NE(at, std::string::npos) << condition << "\n" << printed;
    const std::string line = printed.substr(at + 1, printed.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(std::string(" ") +
                        Fixed(row["dc_vertol_in"].get<double>() * units::kCmPerInch, 2)),
              std::string::npos)
        << line;
  }
}

TEST(TrimUnits, OneConditionInOneKindOfUnits) {
  for (const char* args : {"--kts 40 --vz 2", "--vx 20 --fpm 100", "--vx 20 --kts 40", "--vx 90",
                           "--vx 20 --vz 16", "--vz 2"}) {
    const auto r = RunVtolsim(std::string("trim ") + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_EQ(r.output.rfind("vtolsim: error: ", 0), 0u) << args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace vtol::test
