// A study directory (`vtolsim sweep --out DIR`, docs/STUDIES.md) as its figures read it:
// cases.csv, stats.json, envelope.csv, study.json and spec.toml, read from the files alone
// (the plot layer does not link the study layer), so a merge of shards and the sweep that
// flew them all draw the same figures.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "base/column_table.h"

namespace vtol::plot {

// One column's entry of stats.json; absent values there are null.
struct OutputStats {
  std::size_t n = 0;
  std::optional<double> mean, sd, mean_minus_3sd, mean_plus_3sd;
};

// stats.json's "touchdown.cep": the radii about the aim point holding 50 % and 95 % of the
// touchdown points.
struct TouchdownCep {
  double aim_x_m = 0;
  std::optional<double> cep50_m, cep95_m;
};

struct StudyFiles {
  std::string spec_name;  // study.json's, e.g. "mc1000.toml"
  std::uint64_t cases = 0;
  base::ColumnTable cases_csv;
  std::map<std::string, OutputStats> stats;  // by cases.csv column
  TouchdownCep cep;
  std::optional<base::ColumnTable> envelope;  // absent when the directory has no envelope.csv
  // spec.toml's [grid] keys in cases.csv's column order (the last varies fastest), and
  // its `runs`, the Monte Carlo cases at each grid point.
  std::vector<std::string> grid_keys;
  std::optional<std::uint64_t> runs;
};

// Whether `dir` holds a study: study.json and cases.csv.
bool IsStudyDirectory(const std::filesystem::path& dir);

// Reads the files of a study directory. Throws InputError naming the file on a missing or
// malformed one.
StudyFiles ReadStudyFiles(const std::filesystem::path& dir);

}  // namespace vtol::plot
