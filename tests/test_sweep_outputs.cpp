// What a sweep writes besides its rows, against independent truth: a case flown again gives
// its row bit for bit; stats.json agrees with the rows; the envelope's first and last
// stations agree with the drawn initial errors and the terminal errors; the worst cases
// kept are the largest; shards merge into the unsharded sweep, and bad shards are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFast = " --no-plots --set sim.dt_s=0.02";

fs::path WriteSpec(const TempDir& tmp, const std::string& name, int runs, int seed) {
  const fs::path spec = tmp.path() / name;
  WriteFile(spec, "base = \"" + ScenePath("run10-nominal.toml") +
                      "\"\nruns = " + std::to_string(runs) + "\nseed = " + std::to_string(seed) +
                      "\n[vary]\n"
                      "\"initial.altitude_offset_m\" = { dist = \"normal\", mean = 0, sd = 15 }\n"
                      "\"wind.wx_mps\" = { dist = \"uniform\", low = -10, high = 10 }\n");
  return spec;
}

// Line `n` (0 = the header) of a file.
std::string Line(const fs::path& file, std::size_t n) {
  const std::string text = ReadFile(file);
  std::size_t start = 0;
  for (std::size_t i = 0; i < n; ++i) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

double Mean(const std::vector<double>& v) {
  double sum = 0;
  for (const double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// Shared by the tests: one 24-case study flown whole, keeping its worst 3 by terminal.dh_m.
class SweepOutputs : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir;
    spec_ = WriteSpec(*tmp_, "study.toml", 24, 5);
    out_ = tmp_->path() / "whole";
    const auto r = RunVtolsim("sweep " + spec_.string() + kFast +
                              " --keep-worst 3 --by terminal.dh_m --out " + out_.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  static void TearDownTestSuite() { delete tmp_; }
  static TempDir* tmp_;
  static fs::path spec_, out_;
};
TempDir* SweepOutputs::tmp_ = nullptr;
fs::path SweepOutputs::spec_, SweepOutputs::out_;

TEST_F(SweepOutputs, ACaseFlownAgainGivesItsRowBitForBit) {
  const fs::path again = tmp_->path() / "case-7";
  const auto r =
      RunVtolsim("sweep " + spec_.string() + kFast + " --case 7 --out " + again.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Line(again / "case.csv", 1), Line(out_ / "cases.csv", 8));
  EXPECT_EQ(Line(again / "case.csv", 0), Line(out_ / "cases.csv", 0));
  const auto summary = nlohmann::json::parse(ReadFile(again / "summary.json"));
  EXPECT_EQ(summary["terminal"]["dh_m"].get<double>(),
            CsvColumn(out_ / "cases.csv", "terminal.dh_m")[7]);
  EXPECT_TRUE(fs::exists(again / "log.csv"));
  EXPECT_NE(ReadFile(again / "scene.toml").find("altitude_offset_m"), std::string::npos);
  // Out of range: refused, nothing written.
  const fs::path none = tmp_->path() / "none";
  const auto beyond = RunVtolsim("sweep " + spec_.string() + " --case 24 --out " + none.string());
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.output.find("--case 24: the study has cases 0 to 23"), std::string::npos)
      << beyond.output;
  EXPECT_FALSE(fs::exists(none));
}

TEST_F(SweepOutputs, StatsAgreeWithTheRows) {
  const auto stats = nlohmann::json::parse(ReadFile(out_ / "stats.json"));
  EXPECT_EQ(stats["cases"], 24);
  EXPECT_EQ(stats["status"]["reached-stop"], 24);
  for (const char* column : {"terminal.dh_m", "terminal.dvz_mps", "wind.wx_mps"}) {
    const std::vector<double> v = CsvColumn(out_ / "cases.csv", column);
    const double mean = Mean(v);
    double squares = 0;
    for (const double x : v) squares += (x - mean) * (x - mean);
    const double sd = std::sqrt(squares / static_cast<double>(v.size() - 1));
    const auto& s = stats["columns"][column];
    EXPECT_EQ(s["n"], v.size()) << column;
    EXPECT_NEAR(s["mean"].get<double>(), mean, 1e-12 * (1 + std::abs(mean))) << column;
    EXPECT_NEAR(s["sd"].get<double>(), sd, 1e-12 * sd) << column;
    EXPECT_NEAR(s["mean_plus_3sd"].get<double>(), mean + 3 * sd, 1e-9) << column;
    EXPECT_EQ(s["min"].get<double>(), *std::min_element(v.begin(), v.end())) << column;
    EXPECT_EQ(s["max"].get<double>(), *std::max_element(v.begin(), v.end())) << column;
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_DOUBLE_EQ(s["percentiles"]["50"].get<double>(), (sorted[11] + sorted[12]) / 2);
  }
  // A start-flare study has no touchdown: no CEP.
  EXPECT_TRUE(stats["touchdown.cep"]["cep50_m"].is_null());
}

// The envelope's first station is the start, where h - h_n is the drawn altitude offset; its
// last is the stop range, where it is the terminal error (both to the millimetre it keeps).
TEST_F(SweepOutputs, TheEnvelopeStartsAtTheDrawnOffsetsAndEndsAtTheTerminalErrors) {
  const fs::path envelope = out_ / "envelope.csv";
  const std::vector<double> x = CsvColumn(envelope, "x_m");
  const std::vector<double> dh_mean = CsvColumn(envelope, "dh_m.mean");
  ASSERT_GE(x.size(), 3u);
  EXPECT_EQ(x.front(), -3500);
  EXPECT_EQ(x.back(), -600);
  EXPECT_EQ(x[1] - x[0], 250);
  EXPECT_NEAR(dh_mean.front(), Mean(CsvColumn(out_ / "cases.csv", "initial.altitude_offset_m")),
              1e-3);
  EXPECT_NEAR(dh_mean.back(), Mean(CsvColumn(out_ / "cases.csv", "terminal.dh_m")), 1e-3);
  EXPECT_NEAR(CsvColumn(envelope, "dvz_mps.mean").back(),
              Mean(CsvColumn(out_ / "cases.csv", "terminal.dvz_mps")), 1e-3);
  // The bands are ordered.
  const std::vector<double> p5 = CsvColumn(envelope, "dh_m.p5"),
                            p95 = CsvColumn(envelope, "dh_m.p95");
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LE(p5[i], p95[i]) << x[i];
}

TEST_F(SweepOutputs, TheWorstCasesKeptAreTheLargestAndCarryTheirRows) {
  std::vector<double> dh = CsvColumn(out_ / "cases.csv", "terminal.dh_m");
  std::vector<std::size_t> order(dh.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::abs(dh[a]) > std::abs(dh[b]); });
  const std::vector<double> kept = CsvColumn(out_ / "worst" / "worst.csv", "case");
  ASSERT_EQ(kept.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(kept[k], static_cast<double>(order[k]));
    char name[32];
    std::snprintf(name, sizeof name, "case-%04zu", order[k]);
    const fs::path dir = out_ / "worst" / name;
    EXPECT_EQ(Line(dir / "case.csv", 1), Line(out_ / "cases.csv", order[k] + 1)) << name;
    EXPECT_TRUE(fs::exists(dir / "log.csv")) << name;
  }
}

TEST_F(SweepOutputs, ShardsMergeIntoTheUnshardedSweep) {
  std::string shards;
  for (int k = 3; k >= 1; --k) {
    const fs::path shard = tmp_->path() / ("shard-" + std::to_string(k));
    const auto r = RunVtolsim("sweep " + spec_.string() + kFast +
                              " --keep-worst 3 --by terminal.dh_m --shard " + std::to_string(k) +
                              "/3 --out " + shard.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    shards.append(" ").append(shard.string());
  }
  const fs::path merged = tmp_->path() / "merged";
  const auto r = RunVtolsim("merge --no-plots " + merged.string() + shards);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"cases.csv", "stations.csv", "stats.json", "envelope.csv", "study.json",
                           "spec.toml", "base.toml", "worst/worst.csv"}) {
    EXPECT_EQ(ReadFile(merged / file), ReadFile(out_ / file)) << file;
  }
}

TEST(Merge, RefusesShardsOfAnotherStudyAMissingOneOrOneTwice) {
  TempDir tmp;
  const fs::path a = WriteSpec(tmp, "a.toml", 4, 1), b = WriteSpec(tmp, "b.toml", 4, 2);
  const auto shard = [&](const fs::path& spec, const std::string& k) {
    const fs::path dir = tmp.path() / (spec.stem().string() + "-" + k);
    const auto r =
        RunVtolsim("sweep " + spec.string() + kFast + " --shard " + k + "/2 --out " + dir.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir.string();
  };
  const std::string a1 = shard(a, "1"), b2 = shard(b, "2");
  const fs::path out = tmp.path() / "merged";
  const auto other = RunVtolsim("merge " + out.string() + " " + a1 + " " + b2);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.output.find(b2 + ": a shard of another spec than " + a1), std::string::npos)
      << other.output;
  const auto missing = RunVtolsim("merge " + out.string() + " " + a1);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("shard 2/2 is missing"), std::string::npos) << missing.output;
  const auto twice = RunVtolsim("merge " + out.string() + " " + a1 + " " + a1);
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.output.find("shard 1/2 given twice"), std::string::npos) << twice.output;
  EXPECT_FALSE(fs::exists(out));
  // Into one of its own shards: it would replace what it reads.
  const std::string a2 = shard(a, "2");
  const std::string before = ReadFile(fs::path(a1) / "cases.csv");
  const auto into = RunVtolsim("merge " + a1 + "/merged " + a1 + " " + a2);
  EXPECT_EQ(into.exit_code, 2);
  EXPECT_NE(into.output.find("lies inside the shard"), std::string::npos) << into.output;
  EXPECT_EQ(ReadFile(fs::path(a1) / "cases.csv"), before);
  // A shard's copy of the base scene edited since: not the study its record describes.
  WriteFile(fs::path(a2) / "base.toml", ReadFile(fs::path(a2) / "base.toml") + "\n# edited\n");
  const auto edited = RunVtolsim("merge " + out.string() + " " + a1 + " " + a2);
  EXPECT_EQ(edited.exit_code, 2);
  EXPECT_NE(edited.output.find("base.toml: is not the file study.json records"), std::string::npos)
      << edited.output;
  EXPECT_FALSE(fs::exists(out));
}

// `--shard 1/1` is a shard like any other, and merges alone into the whole study.
TEST(Merge, OneShardOfOneMergesIntoTheWholeStudy) {
  TempDir tmp;
  const fs::path spec = WriteSpec(tmp, "one.toml", 3, 4);
  const fs::path shard = tmp.path() / "shard", whole = tmp.path() / "whole",
                 merged = tmp.path() / "merged";
  ASSERT_EQ(RunVtolsim("sweep " + spec.string() + kFast + " --shard 1/1 --out " + shard.string())
                .exit_code,
            0);
  EXPECT_FALSE(fs::exists(shard / "stats.json"));
  ASSERT_EQ(RunVtolsim("sweep " + spec.string() + kFast + " --out " + whole.string()).exit_code, 0);
  const auto r = RunVtolsim("merge --no-plots " + merged.string() + " " + shard.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"cases.csv", "stats.json", "envelope.csv", "study.json"}) {
    EXPECT_EQ(ReadFile(merged / file), ReadFile(whole / file)) << file;
  }
}

TEST(Sweep, BadShardsAndWorstOptionsExitTwoAndWriteNothing) {
  TempDir tmp;
  const fs::path spec = WriteSpec(tmp, "s.toml", 2, 1);
  const fs::path out = tmp.path() / "out";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--shard 0/3", "--shard '0/3': K must be from 1 to N"},
      {"--shard 4/3", "--shard '4/3': K must be from 1 to N"},
      {"--shard 2", "--shard '2': expected K/N"},
      {"--keep-worst 2", "--keep-worst needs --by"},
      {"--keep-worst 2 --by touchdown.outcome", "--by 'touchdown.outcome': not a numeric output"},
      {"--keep-worst 2 --by wind.wx_mps", "--by 'wind.wx_mps': not a numeric output"},
      {"--by terminal.dh_m", "--by requires --keep-worst"},
  };
  for (const auto& [options, message] : cases) {
    const auto r = RunVtolsim("sweep " + spec.string() + " " + options + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << options;
    EXPECT_NE(r.output.find(message), std::string::npos) << options << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << options;
  }
}

}  // namespace
}  // namespace vtol::test
