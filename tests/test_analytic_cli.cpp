// vtolsim trim: the JSON of one trim, Table A-I printed whole, and bad input rejected.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "helpers.h"

namespace vtol::test {
namespace {

TEST(AnalyticCli, TrimJsonHoldsBothModels) {
  TempDir tmp;
  const auto file = tmp.path() / "trim.json";
  const auto r = RunVtolsim("trim --kts 40 --fpm -1500 --json " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(ReadFile(file));
  for (const char* key : {"condition", "variant", "analytic", "tables"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"dc_in", "alpha_deg", "theta_deg", "thrust_lb", "h_lb", "dp_lb", "ct",
                          "mu", "lambda", "status"}) {
    EXPECT_TRUE(j["analytic"].contains(key)) << key;
  }
  EXPECT_EQ(j["analytic"]["status"], "converged");
  EXPECT_NEAR(j["analytic"]["dc_in"].get<double>(), 0.92, 0.8);  // Table A-I (2)
  // Table B-III (rate of descent +1500 ft/min) at 40 kts, as printed.
  EXPECT_NEAR(j["tables"]["dc_in"].get<double>(), 1.25071, 1e-4);
  EXPECT_NEAR(j["tables"]["theta_deg"].get<double>(), 6.99471, 1e-4);
  EXPECT_NEAR(j["tables"]["alpha_deg"].get<double>(), 27.2, 0.15);  // Table A-I (1)
  EXPECT_NEAR(j["condition"]["gamma_deg"].get<double>(), -20.3, 0.05);
  EXPECT_EQ(j["tables"]["outside"], false);
  EXPECT_NE(r.output.find("collective dc [in]"), std::string::npos) << r.output;
}

TEST(AnalyticCli, TableA1PrintsEveryRowBesideBothColumns) {
  TempDir tmp;
  const auto file = tmp.path() / "a1.json";
  const auto r = RunVtolsim("trim --table-a1 --json " + file.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* printed : {"5.94", "6.12", "-14.50", "7.36", "-10.50", "4.80", "27.10"}) {
    EXPECT_NE(r.output.find(printed), std::string::npos) << printed << "\n" << r.output;
  }
  const auto j = nlohmann::json::parse(ReadFile(file));
  ASSERT_EQ(j["rows"].size(), 7u);
  EXPECT_LT(j["max_abs_diff_report"]["dc_in"].get<double>(), 0.8);
  EXPECT_LT(j["max_abs_diff_report"]["alpha_deg"].get<double>(), 1.2);
  EXPECT_EQ(j["rows"][3]["climb_fpm"], 1500.0);
  EXPECT_NEAR(j["rows"][3]["tables"]["dc_in"].get<double>(), 6.39, 0.006);  // (1)
}

TEST(AnalyticCli, NoTrimIsAFailureWithAReason) {
  const auto r = RunVtolsim("trim --kts 0 --fpm 1500");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no trim"), std::string::npos) << r.output;
}

TEST(AnalyticCli, BadOptionsExitTwoWithAMessage) {
  const std::pair<const char*, const char*> cases[] = {
      {"trim --kts -5", "0 to 160"},
      {"trim --kts 161", "0 to 160"},
      {"trim --kts 40 --fpm 4000", "3000"},
      {"trim", "--table-a1"},
      {"trim --kts 40 --table-a1", "either"},
      {"trim --kts 40 --inflow guess", "inflow"},
      {"trim --kts 40 --disk-area 0", "disk-area"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunVtolsim(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
  const auto help = RunVtolsim("trim --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--table-a1"), std::string::npos);
}

}  // namespace
}  // namespace vtol::test
