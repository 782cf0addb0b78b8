#include "study/study_record.h"

#include <fmt/format.h>

#include <charconv>
#include <nlohmann/json.hpp>

#include "base/checked_file.h"
#include "base/excerpt.h"
#include "base/input_error.h"
#include "io/provenance.h"
#include "study/case_directory.h"

namespace vtol::study {
namespace {

constexpr int kFormat = 1;

bool ParseWhole(std::string_view text, std::uint64_t& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

std::string RecordText(const StudyRecord& r) {
  nlohmann::ordered_json j;
  j["vtolsim_study"] = kFormat;
  j["spec_name"] = r.spec_name;
  j["spec_sha256"] = r.spec_sha256;
  j["base_sha256"] = r.base_sha256;
  j["settings"] = r.settings;
  j["version"] = r.version;
  j["commit"] = r.commit;
  j["table_sha256"] = r.table_sha256;
  j["cases"] = r.cases;
  if (r.keep_worst) j["keep_worst"] = {{"count", r.keep_worst->count}, {"by", r.keep_worst->by}};
  if (r.shard) j["shard"] = {{"index", r.shard->index}, {"count", r.shard->count}};
  return j.dump(2) + "\n";
}

}  // namespace

Shard ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !ParseWhole(std::string_view(text).substr(0, slash), s.index) ||
      !ParseWhole(std::string_view(text).substr(slash + 1), s.count)) {
    throw InputError(fmt::format("--shard {}: expected K/N, e.g. 2/8", base::QuotedExcerpt(text)));
  }
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    throw InputError(fmt::format("--shard {}: K must be from 1 to N (shards are numbered 1..N)",
                                 base::QuotedExcerpt(text)));
  }
  return s;
}

bool StudyRecord::SameStudy(const StudyRecord& o) const {
  return spec_name == o.spec_name && spec_sha256 == o.spec_sha256 && base_sha256 == o.base_sha256 &&
         settings == o.settings && version == o.version && commit == o.commit &&
         table_sha256 == o.table_sha256 && cases == o.cases && keep_worst == o.keep_worst;
}

StudyRecord ReadStudyRecord(const std::filesystem::path& path) {
  const std::string text = base::ReadWholeFile(path, "study record");
  StudyRecord r;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("vtolsim_study").get<int>() != kFormat) {
      throw InputError(path, 0, "an unknown study record format");
    }
    r.spec_name = j.at("spec_name").get<std::string>();
    r.spec_sha256 = j.at("spec_sha256").get<std::string>();
    r.base_sha256 = j.at("base_sha256").get<std::string>();
    r.settings = j.at("settings").get<std::vector<std::string>>();
    r.version = j.at("version").get<std::string>();
    r.commit = j.at("commit").get<std::string>();
    r.table_sha256 = j.at("table_sha256").get<std::map<std::string, std::string>>();
    r.cases = j.at("cases").get<std::uint64_t>();
    if (j.contains("keep_worst")) {
      r.keep_worst = WorstPolicy{j["keep_worst"].at("count").get<std::uint64_t>(),
                                 j["keep_worst"].at("by").get<std::string>()};
    }
    if (j.contains("shard")) {
      r.shard = Shard{j["shard"].at("index").get<std::uint64_t>(),
                      j["shard"].at("count").get<std::uint64_t>()};
      if (r.shard->count < 1 || r.shard->index < 1 || r.shard->index > r.shard->count) {
        throw InputError(path, 0, "a shard index outside 1..count");
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, std::string("not a study record: ") + e.what());
  }
  if (r.keep_worst) {
    try {
      CheckWorstColumn(r.keep_worst->by);
    } catch (const InputError& e) {
      throw InputError(path, 0, e.what());
    }
  }
  // The copies beside it are what it describes: a merge flies from them.
  const std::filesystem::path dir = path.parent_path();
  for (const auto& [file, sha] :
       {std::pair{"spec.toml", r.spec_sha256}, {"base.toml", r.base_sha256}}) {
    if (io::Sha256Hex(dir / file) != sha) {
      throw InputError(dir / file, 0, "is not the file study.json records (edited since?)");
    }
  }
  return r;
}

StudyRecord ThisBuild(const sim::SimModel& model, const std::filesystem::path& data_dir) {
  const io::Provenance provenance = io::MakeProvenance(model, data_dir, sim::SceneDef{});
  StudyRecord r;
  r.version = provenance.version;
  r.commit = provenance.commit;
  r.table_sha256.insert(provenance.file_sha256.begin(), provenance.file_sha256.end());
  return r;
}

void WriteStudyDescription(const std::filesystem::path& dir, const std::string& spec_text,
                           const std::string& base_text, StudyRecord record) {
  base::WriteWholeFile(dir / "spec.toml", spec_text);
  base::WriteWholeFile(dir / "base.toml", base_text);
  record.spec_sha256 = io::Sha256Hex(dir / "spec.toml");
  record.base_sha256 = io::Sha256Hex(dir / "base.toml");
  base::WriteWholeFile(dir / "study.json", RecordText(record));
}

}  // namespace vtol::study
