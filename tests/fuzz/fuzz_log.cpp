// libFuzzer target: the one log reader (base::ReadLog) on any bytes, with a small row cap and
// with the default; then what the plots and the renderer make of a log it accepts, and the
// renderer's frame schedule over it (the frame cap is counted before the count can overflow);
// and the same bytes as a study's table (base::ReadColumnTable, cases.csv's reader, which
// shares the log's line reader).
#include <cstddef>
#include <cstdint>

#include "base/column_table.h"
#include "base/input_error.h"
#include "base/log_reader.h"
#include "input_as_file.h"
#include "plot/run_log.h"
#include "render/error.h"
#include "render/flight_log.h"
#include "render/frame_times.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = vtol::fuzz::InputAsFile(data, size, "log.csv");
  try {
    vtol::base::ReadLog(path, 8);
  } catch (const vtol::InputError&) {
  }
  try {
    vtol::base::ReadColumnTable(path, {"phase", "status"});
  } catch (const vtol::InputError&) {
  }
  try {
    vtol::plot::RunLog::Read(path);
  } catch (const vtol::InputError&) {
  }
  try {
    const vtol::render::FlightLog log = vtol::render::ReadFlightLog(path);
    vtol::render::ScheduleFrames(log, 30.0, {}, {});
    vtol::render::ScheduleFrames(log, 240.0, log.x_m.front(), log.x_m.back());
  } catch (const vtol::render::Error&) {
  }
  return 0;
}
