// study.json: which study a directory holds (or which shard of it), so that a merge can
// check that its shards belong together, and a kept case can be flown again.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sim/model.h"

namespace vtol::study {

// Every count-th case, from case index - 1 on: `--shard K/N` (1 <= K <= N), as a Slurm job
// array's task K of N runs it. A whole study has none; `--shard 1/1` is a shard of one.
struct Shard {
  std::uint64_t index = 1, count = 1;
  // How many of a study's `total` cases are this shard's.
  std::uint64_t CasesIn(std::uint64_t total) const {
    return total / count + (total % count >= index ? 1 : 0);
  }
  bool operator==(const Shard&) const = default;
};

// "K/N"; throws InputError naming the option otherwise.
Shard ParseShard(const std::string& text);

// --keep-worst K --by COLUMN.
struct WorstPolicy {
  std::uint64_t count = 0;
  std::string by;
  bool operator==(const WorstPolicy&) const = default;
};

struct StudyRecord {
  std::string spec_name;                 // the spec's file name, as the sweep was given it
  std::string spec_sha256, base_sha256;  // of DIR/spec.toml and DIR/base.toml
  std::vector<std::string> settings;     // --set, applied to the base scene
  std::string version, commit;           // the vtolsim that flew it
  std::map<std::string, std::string> table_sha256;  // the data files its model read
  std::uint64_t cases = 0;                          // in the whole study
  std::optional<WorstPolicy> keep_worst;
  std::optional<Shard> shard;  // a shard's; none for a whole study

  // Everything but the shard: the shards of one study agree on it.
  bool SameStudy(const StudyRecord& other) const;
};

// The vtolsim and the tables flying now, as a record holds them: version, commit and
// table_sha256 filled in, the rest empty.
StudyRecord ThisBuild(const sim::SimModel& model, const std::filesystem::path& data_dir);

// Writes dir/spec.toml and dir/base.toml (the texts, as read), then dir/study.json: `record`
// with their digests filled in.
void WriteStudyDescription(const std::filesystem::path& dir, const std::string& spec_text,
                           const std::string& base_text, StudyRecord record);
// Throws InputError naming the file, also when spec.toml or base.toml beside it is not the
// file its digest says.
StudyRecord ReadStudyRecord(const std::filesystem::path& path);

}  // namespace vtol::study
