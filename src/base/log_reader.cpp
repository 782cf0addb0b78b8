#include "base/log_reader.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

#include "base/csv.h"
#include "base/excerpt.h"
#include "base/input_error.h"
#include "base/input_file.h"
#include "base/line_reader.h"
#include "base/log_schema.h"

namespace vtol::base {
namespace {

bool IsBlank(const std::vector<std::string_view>& fields) {
  return fields.size() == 1 && fields.front().empty();
}

// The shortest text that reads back as `value`, as vtolsim writes its numbers.
std::string NumberText(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

// The header's names: none empty, none twice, the time among them, not too many. Returns
// the phase's column, if there is one.
std::optional<std::size_t> CheckHeader(const std::vector<std::string_view>& header,
                                       const std::filesystem::path& path, int line) {
  if (header.size() > kMaxLogColumns) {
    throw InputError(path, line,
                     "the header has " + std::to_string(header.size()) +
                         " columns, more than the " + std::to_string(kMaxLogColumns) +
                         " a log may have (vtolsim writes " + std::to_string(kLogColumns.size()) +
                         ")");
  }
  std::optional<std::size_t> phase;
  std::set<std::string_view> seen;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c].empty()) {
      throw InputError(path, line,
                       "column " + std::to_string(c + 1) + " of the header has no name");
    }
    if (!seen.insert(header[c]).second) {
      throw InputError(path, line,
                       "column '" + Excerpt(header[c]) + "' appears twice in the header");
    }
    if (header[c] == log_column::phase) phase = c;
  }
  bool has_time = false;
  for (const std::string_view name : header) has_time = has_time || name == log_column::t_s;
  if (!has_time) {
    throw InputError(path, line,
                     "the header has no column 't_s': the first line of a log names its "
                     "columns (t_s, x_m, ..., phase)");
  }
  return phase;
}

}  // namespace

std::optional<std::size_t> LogColumns::Find(std::string_view name) const {
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c] == name) return c;
  }
  return std::nullopt;
}

const std::vector<double>& LogColumns::Column(std::string_view name) const {
  const std::optional<std::size_t> c = Find(name);
  if (!c) throw InputError(path, 0, "no column '" + std::string(name) + "'");
  return numbers[*c];
}

LogColumns ReadLog(const std::filesystem::path& path, std::size_t max_rows) {
  LogColumns log;
  log.path = path;
  std::error_code error;
  if (std::filesystem::is_directory(log.path, error)) log.path /= "log.csv";
  const InputFile file = OpenInputFile(log.path, "run log", kMaxTableFileBytes);
  LineReader lines(file.get(), log.path, "run log", kMaxLogLineBytes);
  std::string_view line;
  std::vector<std::string_view> fields;
  std::vector<std::string> header;
  std::optional<std::size_t> phase_column;
  std::vector<std::size_t> number_fields;  // the header's field of each of log.numbers
  std::size_t time = 0;                    // t_s's index in log.numbers
  while (lines.Next(&line)) {
    SplitCsvLine(line, &fields);
    if (IsBlank(fields)) continue;
    if (header.empty()) {
      phase_column = CheckHeader(fields, log.path, lines.number());
      for (std::size_t c = 0; c < fields.size(); ++c) {
        header.emplace_back(fields[c]);
        if (c == phase_column) continue;
        if (fields[c] == log_column::t_s) time = number_fields.size();
        number_fields.push_back(c);
        log.names.emplace_back(fields[c]);
      }
      log.numbers.resize(number_fields.size());
      continue;
    }
    if (fields.size() != header.size()) {
      throw InputError(log.path, lines.number(),
                       "expected " + std::to_string(header.size()) + " fields, found " +
                           std::to_string(fields.size()));
    }
    if (log.rows == max_rows) {
      throw InputError(log.path, lines.number(),
                       "more than " + std::to_string(max_rows) +
                           " data rows, the most a log may have (a run logs a row per step and "
                           "takes at most 4e6 steps): thin it, `vtolsim run --log-every N` "
                           "logs every Nth step");
    }
    for (std::size_t n = 0; n < number_fields.size(); ++n) {
      const std::string_view text = fields[number_fields[n]];
      double value = 0;
      if (!ParseCsvNumber(text, &value) || !std::isfinite(value)) {
        throw InputError(log.path, lines.number(),
                         "column '" + Excerpt(log.names[n]) + "': '" + Excerpt(text) +
                             "' is not a finite number");
      }
      log.numbers[n].push_back(value);
    }
    const std::vector<double>& t_s = log.numbers[time];
    if (log.rows > 0 && !(t_s[log.rows] > t_s[log.rows - 1])) {
      throw InputError(log.path, lines.number(),
                       "t_s = " + NumberText(t_s[log.rows]) +
                           " does not come after the row before's " +
                           NumberText(t_s[log.rows - 1]) + ": time increases down a log");
    }
    if (phase_column) {
      const std::string_view phase = fields[*phase_column];
      if (phase.size() > kMaxLogPhaseBytes) {
        throw InputError(log.path, lines.number(),
                         "phase '" + Excerpt(phase) + "' is longer than " +
                             std::to_string(kMaxLogPhaseBytes) +
                             " characters: not a phase vtolsim logs (level, glide, ...)");
      }
      log.phase.emplace_back(phase);
    }
    ++log.rows;
  }
  if (header.empty()) throw InputError(log.path, 0, "the run log is empty (no header line)");
  return log;
}

}  // namespace vtol::base
