#include "study/merge.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <string_view>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "base/input_file.h"
#include "base/line_reader.h"

namespace vtol::study {
namespace {

namespace fs = std::filesystem;

// What differs between two records of a study, for the refusal.
std::string Difference(const StudyRecord& a, const StudyRecord& b) {
  if (a.spec_name != b.spec_name || a.spec_sha256 != b.spec_sha256) return "another spec";
  if (a.base_sha256 != b.base_sha256) return "another base scene";
  if (a.settings != b.settings) return "other --set settings";
  if (a.version != b.version || a.commit != b.commit) {
    return fmt::format("another vtolsim build ({} {} against {} {})", b.version, b.commit,
                       a.version, a.commit);
  }
  if (a.table_sha256 != b.table_sha256) return "other data tables";
  if (a.keep_worst != b.keep_worst) return "another --keep-worst";
  return "another case count";
}

// Copies the shards' rows of `file` into `out` in case order: case i is the next row of shard
// i mod N, and must say so.
void Interleave(const std::vector<fs::path>& by_shard, const std::string& file, std::uint64_t cases,
                const fs::path& out_path) {
  // Every shard's file is open at once (many shards may meet the open-file limit: "Too many
  // open files"), each opened, then checked, and read a line at a time.
  std::vector<base::InputFile> files;
  std::vector<base::LineReader> in;
  files.reserve(by_shard.size());
  in.reserve(by_shard.size());
  std::string header;
  std::string_view line;
  for (const fs::path& dir : by_shard) {
    files.push_back(base::OpenInputFile(dir / file, "shard's file", base::kMaxTableFileBytes));
    in.emplace_back(files.back().get(), dir / file, "shard's file", base::kMaxTableLineBytes);
    if (!in.back().Next(&line)) throw InputError(dir / file, 0, "empty: no header");
    if (header.empty()) header = line;
    if (line != header) throw InputError(dir / file, 1, "another header than the other shards'");
  }
  const auto fields = static_cast<std::size_t>(std::count(header.begin(), header.end(), ','));
  base::CheckedFile out(out_path);
  std::string block = header + "\n";
  for (std::uint64_t i = 0; i < cases; ++i) {
    const std::size_t s = i % by_shard.size();
    const fs::path path = by_shard[s] / file;
    if (!in[s].Next(&line)) {
      throw InputError(path, 0, fmt::format("ends before case {}: an unfinished shard?", i));
    }
    const std::string id = fmt::format("{},", i);
    if (line.compare(0, id.size(), id) != 0) {
      throw InputError(path, in[s].number(), fmt::format("expected case {} here", i));
    }
    if (static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) != fields) {
      throw InputError(path, in[s].number(), "another field count than the header's");
    }
    block.append(line);
    block += '\n';
    if (block.size() >= (1 << 16)) {
      out.Write(block);
      block.clear();
    }
  }
  for (std::size_t s = 0; s < by_shard.size(); ++s) {
    if (in[s].Next(&line) && !line.empty()) {
      throw InputError(by_shard[s] / file, in[s].number(), "rows beyond the study's cases");
    }
  }
  out.Write(block);
  out.Close();
}

}  // namespace

ShardSet CheckShards(const std::vector<fs::path>& shard_dirs, const fs::path& out) {
  if (shard_dirs.empty()) throw InputError("merge: no shard directories given");
  std::map<std::uint64_t, fs::path> seen;
  ShardSet set;
  const fs::path out_path = fs::weakly_canonical(fs::absolute(out));
  // a is b or lies below it.
  const auto within = [](const fs::path& a, const fs::path& b) {
    const auto [end, _] = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
    return end == b.end();
  };
  for (const fs::path& dir : shard_dirs) {
    const fs::path dir_path = fs::weakly_canonical(fs::absolute(dir));
    if (within(out_path, dir_path) || within(dir_path, out_path)) {
      throw InputError(out, 0,
                       "is, holds or lies inside the shard " + dir.string() +
                           ": the merge would replace what it reads");
    }
    const fs::path record_path = dir / "study.json";
    std::error_code error;
    if (!fs::is_regular_file(record_path, error)) {
      throw InputError(dir, 0,
                       "not a study shard (no study.json): written by vtolsim sweep --shard?");
    }
    const StudyRecord r = ReadStudyRecord(record_path);
    if (!r.shard) {
      throw InputError(dir, 0, "a whole study, not a shard (sweep --shard K/N writes shards)");
    }
    const Shard shard = *r.shard;
    if (seen.empty()) {
      set.study = r;
    } else if (!set.study.SameStudy(r)) {
      throw InputError(dir, 0,
                       fmt::format("a shard of {} than {}", Difference(set.study, r),
                                   seen.begin()->second.string()));
    } else if (shard.count != set.study.shard->count) {
      throw InputError(dir, 0,
                       fmt::format("shard {}/{}, but {} is one of {}", shard.index, shard.count,
                                   seen.begin()->second.string(), set.study.shard->count));
    }
    const auto [at, fresh] = seen.emplace(shard.index, dir);
    if (!fresh) {
      throw InputError(dir, 0,
                       fmt::format("shard {}/{} given twice (also {})", shard.index, shard.count,
                                   at->second.string()));
    }
  }
  const std::uint64_t count = set.study.shard->count;
  for (std::uint64_t k = 1; k <= count; ++k) {
    if (!seen.count(k)) throw InputError(fmt::format("merge: shard {}/{} is missing", k, count));
    set.by_index.push_back(seen.at(k));
  }
  set.study.shard.reset();
  return set;
}

void MergeShardRows(const ShardSet& set, const fs::path& dir) {
  for (const char* file : {"cases.csv", "stations.csv"}) {
    Interleave(set.by_index, file, set.study.cases, dir / file);
  }
}

}  // namespace vtol::study
