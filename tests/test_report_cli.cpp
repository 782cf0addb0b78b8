// vtolsim report on the command line: the page of a real run and of a real study holds
// their files' figures and numbers; it is written as every output is (docs/OUTPUTS.md):
// only over a report.html of vtolsim's, and bad input is exit code 2 with nothing left.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "helpers.h"
#include "report_html_parse.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

// Names in `dir` (hidden ones too: a staging directory left behind would show).
std::vector<std::string> Entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Run 11 flown with its plots into `tmp`.
fs::path Run11(const TempDir& tmp) {
  const fs::path dir = tmp.path() / "run11";
  const auto r = RunVtolsim("run " + ScenePath("run11-high50.toml") + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

TEST(ReportCli, ARunsPageHoldsItsFiguresAndSummaryJsonsNumbers) {
  TempDir tmp;
  const fs::path dir = Run11(tmp);
  const auto r = RunVtolsim("report " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("report.html"), std::string::npos) << r.output;
  const std::string page = ReadFile(dir / "report.html");
  // Every SVG of the directory, byte for byte.
  const auto images = InlinedImages(page);
  std::size_t svgs = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".svg") continue;
    ++svgs;
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(images.count(name)) << name;
    EXPECT_EQ(images.at(name), ReadFile(e.path())) << name;
  }
  EXPECT_EQ(svgs, 5u);  // altitude, approach, vx, vz, history
  EXPECT_EQ(images.size(), svgs);
  // Every number of summary.json but the provenance, as the file holds it.
  nlohmann::json summary = nlohmann::json::parse(ReadFile(dir / "summary.json"));
  summary.erase("provenance");
  const nlohmann::json leaves = summary.flatten();
  const auto rows = TableRows(page, "summary");
  ASSERT_EQ(rows.size(), leaves.size());
  std::size_t numbers = 0;
  for (const auto& row : rows) {
    const std::string pointer = JsonPointerOf(row[0]);
    ASSERT_TRUE(leaves.contains(pointer)) << row[0];
    if (leaves.at(pointer).is_number()) {
      EXPECT_EQ(std::stod(row[1]), leaves.at(pointer).get<double>()) << row[0];
      ++numbers;
    }
  }
  EXPECT_GT(numbers, 20u);
  // The scene as written, and the report.html recorded in the manifest as vtolsim's.
  EXPECT_NE(page.find(ReadFile(dir / "scene.toml").substr(0, 40)), std::string::npos);
  const auto manifest = nlohmann::json::parse(ReadFile(dir / ".vtolsim-manifest.json"));
  EXPECT_TRUE(manifest["outputs"]["report"]["files"].contains("report.html"));
  // Again: replaced, as vtolsim's own.
  EXPECT_EQ(RunVtolsim("report " + dir.string()).exit_code, 0);
}

TEST(ReportCli, AVideoIsEmbeddedWhenSmallAndLinkedWhenLarge) {
  TempDir tmp;
  const fs::path dir = Run11(tmp);
  std::string small;
  for (int i = 0; i < 3000; ++i) small += static_cast<char>(i * 7);
  WriteFile(dir / "approach.mp4", small);
  {
    // A sparse file over the embedding limit: linked, never read.
    std::ofstream big(dir / "chase cam.mp4", std::ios::binary);
    big.seekp((17 << 20) - 1);
    big.put('\0');
  }
  const auto r = RunVtolsim("report " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 embedded, 1 linked"), std::string::npos) << r.output;
  const std::string page = ReadFile(dir / "report.html");
  const std::string src = "src=\"data:video/mp4;base64,";
  const std::size_t at = page.find(src);
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(
      DecodeBase64(page.substr(at + src.size(), page.find('"', at + src.size()) - at - src.size())),
      small);
  EXPECT_NE(page.find("src=\"chase%20cam.mp4\""), std::string::npos);
}

TEST(ReportCli, AStudysPageHoldsItsStatisticsAndFigures) {
  TempDir tmp;
  const fs::path spec = tmp.path() / "small.toml", dir = tmp.path() / "study";
  WriteFile(spec, "base = \"" + ScenePath("run10-nominal.toml") +
                      "\"\nruns = 8\nseed = 5\n[vary]\n\"initial.altitude_offset_m\" = { dist = "
                      "\"normal\", mean = 0.0, sd = 10.0 }\n");
  const auto sweep =
      RunVtolsim("sweep " + spec.string() +
                 " --set sim.dt_s=0.02 --keep-worst 2 --by terminal.dh_m --out " + dir.string());
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  const auto r = RunVtolsim("report " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = ReadFile(dir / "report.html");
  const auto images = InlinedImages(page);
  EXPECT_GE(images.size(), 6u);  // histograms, scatter, envelopes
  for (const auto& [name, svg] : images) EXPECT_EQ(svg, ReadFile(dir / name)) << name;
  const auto stats = nlohmann::json::parse(ReadFile(dir / "stats.json"));
  const auto rows = TableRows(page, "stats");
  ASSERT_EQ(rows.size(), stats["columns"].size() + 1);
  std::size_t checked = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const nlohmann::json& column = stats["columns"].at(rows[i][0]);
    for (std::size_t k = 0; k < rows[0].size(); ++k) {
      std::string key = rows[0][k];
      const nlohmann::json* value = nullptr;
      if (key == "mean" || key == "sd" || key == "min" || key == "max" || key == "n") {
        value = &column[key];
      } else if (key.starts_with("p") && column.contains("percentiles")) {
        value = &column["percentiles"][key.substr(1)];
      }
      if (value == nullptr || !value->is_number()) continue;
      EXPECT_EQ(std::stod(rows[i][k]), value->get<double>()) << rows[i][0] << " " << key;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50u);
  EXPECT_EQ(TableRows(page, "worst").size(), 3u);  // header and the 2 kept
}

TEST(ReportCli, AReportHtmlVtolsimDidNotWriteIsRefused) {
  TempDir tmp;
  const fs::path dir = Run11(tmp);
  WriteFile(dir / "report.html", "my notes");
  const auto r = RunVtolsim("report " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("report.html"), std::string::npos) << r.output;
  EXPECT_EQ(ReadFile(dir / "report.html"), "my notes");
  EXPECT_EQ(RunVtolsim("report --force " + dir.string()).exit_code, 0);
  EXPECT_NE(ReadFile(dir / "report.html"), "my notes");
}

TEST(ReportCli, BadInputIsExitTwoNamingTheFileWithNothingLeft) {
  TempDir tmp;
  const fs::path empty = tmp.path() / "empty";
  fs::create_directories(empty);
  auto r = RunVtolsim("report " + empty.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("neither a run"), std::string::npos) << r.output;
  EXPECT_TRUE(Entries(empty).empty());

  const fs::path bad = tmp.path() / "bad";
  fs::create_directories(bad);
  WriteFile(bad / "summary.json", "{\"scene\": ");
  r = RunVtolsim("report " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("summary.json"), std::string::npos) << r.output;
  EXPECT_EQ(Entries(bad), (std::vector<std::string>{"summary.json"}));

  WriteFile(bad / "summary.json", "[1, 2]");
  r = RunVtolsim("report " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a JSON object"), std::string::npos) << r.output;

  WriteFile(bad / "summary.json", "{}");
  fs::create_directories(bad / "fig.svg");  // a directory where a figure goes
  r = RunVtolsim("report " + bad.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("fig.svg"), std::string::npos) << r.output;
  EXPECT_EQ(Entries(bad), (std::vector<std::string>{"fig.svg", "summary.json"}));

  r = RunVtolsim("report " + (tmp.path() / "missing").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace vtol::test
