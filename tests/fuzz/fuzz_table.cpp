// libFuzzer target: the table CSV reader (base/csv.h) behind each kind of table the project
// reads: a trim table (tables/table_b*.csv, alone and beside the shipped ones), Table 2's
// weights, Table 3's stored guidance and a run's schedule.csv; then a lookup in each table it
// accepts, at its ends and beyond them.
#include <cstddef>
#include <cstdint>

#include "base/input_error.h"
#include "guidance/schedule.h"
#include "guidance/synthesis.h"
#include "input_as_file.h"
#include "io/schedule_csv.h"
#include "tables/trim_table.h"

namespace {

const std::filesystem::path kTables = VTOL_FUZZ_DATA_DIR "/tables";

void LookUp(const vtol::tables::TrimTable& table) {
  for (const double vx_mps : {-100.0, 0.0, 20.0, 1e9}) {
    for (const double vz_mps : {-1e9, -7.6, 0.0, 7.6}) table.Lookup(vx_mps, vz_mps);
  }
}

void LookUp(const vtol::guidance::GuidanceSchedule& schedule) {
  for (const double x_m : {-1e9, -3000.0, -100.0, 0.0, 1e9}) schedule.At(x_m);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vtol::InputError;
  const std::filesystem::path path = vtol::fuzz::InputAsFile(data, size, "table.csv");
  try {
    LookUp(vtol::tables::TrimTable::Load({path}));
  } catch (const InputError&) {
  }
  try {
    LookUp(vtol::tables::TrimTable::Load(
        {kTables / "table_b2_rod_0fpm.csv", path, kTables / "table_b4_rod_minus1500fpm.csv"}));
  } catch (const InputError&) {
  }
  try {
    vtol::guidance::LoadTable2(path);
  } catch (const InputError&) {
  }
  try {
    LookUp(vtol::guidance::GuidanceSchedule::LoadTable3(path));
  } catch (const InputError&) {
  }
  try {
    LookUp(vtol::io::ReadScheduleCsv(path));
  } catch (const InputError&) {
  }
  return 0;
}
