#include "report/report_inputs.h"

#include <algorithm>
#include <limits>
#include <string_view>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "base/input_file.h"

namespace vtol::report {
namespace {

namespace fs = std::filesystem;

nlohmann::json ReadJsonObject(const fs::path& path, std::string_view what) {
  const std::string text = base::ReadWholeFile(path, what, base::kMaxTextFileBytes);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object())
    throw InputError(path, 0, std::string("the ") + std::string(what) + " is not a JSON object");
  return j;
}

std::optional<NamedText> ReadIfPresent(const fs::path& dir, const std::string& name,
                                       std::string_view what) {
  const fs::path path = dir / name;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return std::nullopt;
  return NamedText{name, base::ReadWholeFile(path, what, base::kMaxTextFileBytes)};
}

// The names of the directory's entries ending in `extension`, sorted (bytewise, so the
// order is the same in every locale). Links are followed only as far as CheckInputFile
// allows: to a regular file.
std::vector<std::string> NamesEndingIn(const fs::path& dir, std::string_view extension) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > extension.size() && !name.starts_with(".") && name.ends_with(extension)) {
      names.push_back(name);
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

std::optional<DirectoryKind> KindOf(const fs::path& dir) {
  if (fs::exists(dir / "study.json") && fs::exists(dir / "cases.csv")) return DirectoryKind::kStudy;
  if (fs::exists(dir / "summary.json")) return DirectoryKind::kRun;
  return std::nullopt;
}

ReportInputs ReadReportInputs(const fs::path& dir, std::string generator) {
  if (!fs::is_directory(dir)) throw InputError(dir, 0, "not a directory");
  const std::optional<DirectoryKind> kind = KindOf(dir);
  if (!kind) {
    throw InputError(dir, 0,
                     "holds neither a run (summary.json, from `vtolsim run`) nor a study "
                     "(study.json and cases.csv, from `vtolsim sweep`)");
  }
  ReportInputs in;
  in.kind = *kind;
  in.directory = dir.string();
  in.generator = std::move(generator);
  const auto add_source = [&](const char* name, std::string_view what) {
    if (auto text = ReadIfPresent(dir, name, what)) in.sources.push_back(std::move(*text));
  };
  if (in.kind == DirectoryKind::kRun) {
    in.summary = ReadJsonObject(dir / "summary.json", "run summary");
    add_source("scene.toml", "scene file");
  } else {
    in.study = ReadJsonObject(dir / "study.json", "study record");
    if (in.study.contains("shard")) {
      throw InputError(dir, 0,
                       "is a shard of a study: report the merged study (vtolsim merge OUT "
                       "SHARD_DIR...)");
    }
    in.stats = ReadJsonObject(dir / "stats.json", "study statistics");
    add_source("spec.toml", "study spec");
    add_source("base.toml", "base scene");
    in.worst_csv = ReadIfPresent(dir, "worst/worst.csv", "worst cases table");
  }
  const std::vector<std::string> svgs = NamesEndingIn(dir, ".svg");
  if (svgs.size() > kMaxFigures) {
    throw InputError(dir, 0,
                     "holds " + std::to_string(svgs.size()) +
                         " SVG figures; a report shows at most " + std::to_string(kMaxFigures));
  }
  std::uintmax_t figures_bytes = 0;
  for (const std::string& name : svgs) {
    const fs::path path = dir / name;
    base::CheckInputFile(path, "SVG figure", kMaxFiguresBytes);
    figures_bytes += fs::file_size(path);
    if (figures_bytes > kMaxFiguresBytes) {
      throw InputError(dir, 0,
                       "holds more than " + std::to_string(kMaxFiguresBytes >> 20) +
                           " MiB of SVG figures, more than a report shows");
    }
    in.figures.push_back({name, base::ReadWholeFile(path, "SVG figure", kMaxFiguresBytes)});
  }
  for (const std::string& name : NamesEndingIn(dir, ".mp4")) {
    const fs::path path = dir / name;
    // Checked as an input file whatever its size, so a FIFO named x.mp4 is refused, not
    // linked; only one small enough to embed is read.
    base::CheckInputFile(path, "video", std::numeric_limits<std::uintmax_t>::max());
    Video video{name, fs::file_size(path), std::nullopt};
    if (video.bytes <= kMaxEmbeddedVideoBytes) {
      video.mp4 = base::ReadWholeFile(path, "video", kMaxEmbeddedVideoBytes);
    }
    in.videos.push_back(std::move(video));
  }
  return in;
}

}  // namespace vtol::report
