// What `vtolsim report` shows of a directory, read from its files: a run directory
// (`vtolsim run`, `sweep --case`: summary.json, scene.toml, its figures) or a study directory
// (`vtolsim sweep`, `merge`: study.json, stats.json, spec.toml, base.toml, its figures).
// The page is a pure function of these (report/report_page.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vtol::report {

// The most figures read and their largest total size (gnuplot's SVG of a run is about
// 200 KB, a study's eleven figures about 1 MB), so a page is never of unbounded size.
inline constexpr std::size_t kMaxFigures = 200;
inline constexpr std::uintmax_t kMaxFiguresBytes = 64u << 20;  // 64 MiB
// A video of at most this size is embedded in the page (base64, a third larger); a larger
// one is linked by its relative file name, so the page stays small enough to open and mail
// (the demo's 30 s approach at 1280x720 is about 5 MB).
inline constexpr std::uintmax_t kMaxEmbeddedVideoBytes = 16u << 20;  // 16 MiB

enum class DirectoryKind { kRun, kStudy };

struct NamedText {
  std::string name;  // the file's name in the directory
  std::string text;  // its bytes, as read
};

struct Video {
  std::string name;                // the file's name in the directory ("approach.mp4")
  std::uintmax_t bytes = 0;        // its size
  std::optional<std::string> mp4;  // its bytes when embedded (bytes <= the limit)
};

struct ReportInputs {
  DirectoryKind kind = DirectoryKind::kRun;
  std::string directory;  // as given on the command line, for the heading
  // A run: summary.json. A study: study.json, stats.json (both objects).
  nlohmann::json summary;
  nlohmann::json study;
  nlohmann::json stats;
  // A run: scene.toml. A study: spec.toml, base.toml. Those present, in that order.
  std::vector<NamedText> sources;
  std::optional<NamedText> worst_csv;  // a study's worst/worst.csv, if kept
  std::vector<NamedText> figures;      // every *.svg of the directory, by name
  std::vector<Video> videos;           // every *.mp4 of the directory, by name
  std::string generator;               // "vtolsim 0.1 (commit ...)", who wrote the page
};

// Whether `dir` holds a study (study.json and cases.csv) or a run (summary.json).
std::optional<DirectoryKind> KindOf(const std::filesystem::path& dir);

// Reads what the page shows. Only regular files of bounded size are read
// (base/input_file.h); throws InputError naming the file for one that is missing, too large
// or not the JSON object it should be, and naming the directory when it is neither a run
// nor a study.
ReportInputs ReadReportInputs(const std::filesystem::path& dir, std::string generator);

}  // namespace vtol::report
