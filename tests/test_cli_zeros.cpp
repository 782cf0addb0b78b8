// No negative zeros in the tables table4 and gains print (cli/fixed_text.h): a value that
// rounds to zero prints as 0.00, as TR-64's own zeros.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "helpers.h"

namespace vtol::test {
namespace {

// The printed tables' numbers that read as zero: a minus sign before one of them is the sign
// of a value the table does not show.
TEST(CliTables, Table4AndGainsPrintNoNegativeZero) {
  TempDir tmp;
  const auto t = RunVtolsim("table4 --json " + (tmp.path() / "t4.json").string());
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_EQ(t.output.find("-0.00 "), std::string::npos) << t.output;
  EXPECT_EQ(t.output.find("+0.00 "), std::string::npos) << t.output;
  // Run 10's errors are all below half a centimetre (per second), some negative (the JSON):
  // each prints as 0.00.
  const auto j = nlohmann::json::parse(ReadFile(tmp.path() / "t4.json"));
  const auto& ours = j["runs"][0]["ours"];
  ASSERT_EQ(j["runs"][0]["run"], 10);
  bool negative = false;
  for (const char* key : {"dh_m", "dvx_mps", "dvz_mps"}) {
    const double v = ours[key].get<double>();
    ASSERT_LT(std::abs(v), 0.005) << key;
    negative = negative || std::signbit(v);
  }
  EXPECT_TRUE(negative) << "run 10 no longer tests a negative value that rounds to zero";
  const std::vector<std::string> lines = Lines(t.output);
  const auto row10 = std::find_if(lines.begin(), lines.end(),
                                  [](const std::string& l) { return l.rfind(" 10  ", 0) == 0; });
  ASSERT_NE(row10, lines.end()) << t.output;
  // report | ours | ours - report: nine zeros.
  EXPECT_EQ(Count(*row10, " 0.00"), 9u) << *row10;

  const auto g = RunVtolsim("gains --json " + (tmp.path() / "g.json").string());
  ASSERT_EQ(g.exit_code, 0) << g.output;
  // The synthesized C_Vx is a negative zero at x = -3000 m (the JSON): printed "-0.00000".
  const auto gains = nlohmann::json::parse(ReadFile(tmp.path() / "g.json"));
  const bool negative_zero =
      std::any_of(gains["points"].begin(), gains["points"].end(), [](const nlohmann::json& p) {
        const double v = p["c_vx_per_s"].get<double>();
        return std::signbit(v) && std::abs(v) < 5e-6;
      });
  EXPECT_TRUE(negative_zero) << "gains no longer tests a negative value that rounds to zero";
  for (const std::string& line : Lines(g.output)) {
    EXPECT_EQ(line.find("-0.000"), std::string::npos) << line;
    EXPECT_EQ(line.find("-0.0 "), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace vtol::test
