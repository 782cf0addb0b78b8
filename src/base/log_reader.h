// The one reader of a run's log.csv, for every layer that reads one: the plots
// (plot/run_log.h), the renderer (render/flight_log.h) and, later, the Python package. Its
// result is plain on purpose, columns of doubles and the phase as strings, so that any of
// them can take it over without a type of the others.
//
// The rules (docs/OUTPUTS.md, "Reading a log back"), the same for every reader, each refusal
// an InputError naming the file, the line and, for a field, the column:
//   - a regular file (a run directory means its log.csv); not a FIFO or a device;
//   - the first non-blank line is the header: names not empty, none twice, t_s among them,
//     at most kMaxLogColumns; columns it does not know are read too (a newer log), `phase`
//     is the one text column, its labels at most kMaxLogPhaseBytes long;
//   - every row has as many fields as the header; blank lines are skipped, fields trimmed
//     and unquoted as base/csv.h does;
//   - every field but the phase is a finite number (no nan, no inf);
//   - t_s increases from row to row;
//   - at most kMaxLogRows rows, and no line longer than kMaxLogLineBytes.
// How many rows a reader needs (the renderer two, the plots none) is the reader's own.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vtol::base {

// The most data rows a log may have. A run takes at most 4e6 steps (sim::kMaxLogRows, which
// bounds sim.max_time_s / sim.dt_s; a test holds the two together) and logs its first state
// as well as one step more where max_time_s / dt_s rounds up. Read whole, a log at the cap
// holds about 1 GB of numbers. To read a longer log, thin it: `vtolsim run --log-every N`
// writes every Nth step.
inline constexpr std::size_t kMaxLogRows = 4'000'002;

// No line of a log vtolsim writes comes near this (a row of 31 numbers is under 1 KB); a
// longer one is refused before it is held, so that a file of one endless line is not.
inline constexpr std::size_t kMaxLogLineBytes = 64 * 1024;

// The rows' cap bounds the memory only with the columns' and the phase's: log.csv has 31
// columns (base::kLogColumns), which leaves room for as many again, and its longest phase
// label is 18 characters. At every cap a log holds at most about 2.4 GB; a run's own log
// at the rows' cap, about 1.1 GB.
inline constexpr std::size_t kMaxLogColumns = 64;
inline constexpr std::size_t kMaxLogPhaseBytes = 64;

struct LogColumns {
  std::filesystem::path path;                // the file read, for messages
  std::vector<std::string> names;            // the numeric columns, in the file's order
  std::vector<std::vector<double>> numbers;  // numbers[c]: column names[c], a value per row
  std::vector<std::string> phase;            // a label per row; none when there is no column
  std::size_t rows = 0;

  // The index in names/numbers of the column `name`, if the log has one.
  std::optional<std::size_t> Find(std::string_view name) const;
  // Its values; throws InputError "PATH: no column 'NAME'" when there is none.
  const std::vector<double>& Column(std::string_view name) const;
};

// Reads `path`, a log.csv or a run directory holding one, by the rules above; refuses a
// log of more than `max_rows` data rows (a test's smaller cap; the message says how to
// thin a log).
LogColumns ReadLog(const std::filesystem::path& path, std::size_t max_rows = kMaxLogRows);

}  // namespace vtol::base
