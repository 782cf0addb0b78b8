// `vtolsim merge OUT SHARD_DIR...`: the shards of one study (`sweep --shard K/N`) put back
// together into what the unsharded sweep writes.
#pragma once

#include <filesystem>
#include <vector>

#include "study/study_record.h"

namespace vtol::study {

struct ShardSet {
  StudyRecord study;                            // the whole study's record (no shard)
  std::vector<std::filesystem::path> by_index;  // shard K's directory at K - 1
};

// Checks that the directories are shards 1..N of one study (same spec, base scene, settings,
// build and tables; none missing, none twice), and that `out` is none of them, and neither
// inside one nor around one. Throws InputError naming the directory or the shard otherwise.
ShardSet CheckShards(const std::vector<std::filesystem::path>& shard_dirs,
                     const std::filesystem::path& out);

// Writes dir/cases.csv and dir/stations.csv: the shards' rows interleaved back into case
// order. Throws InputError when a shard's files do not hold its cases.
void MergeShardRows(const ShardSet& set, const std::filesystem::path& dir);

}  // namespace vtol::study
