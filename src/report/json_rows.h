// A JSON document as the rows of a two-column table: summary.json, study.json and the
// provenance shown by `vtolsim report` (docs/REPORT.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace vtol::report {

struct JsonRow {
  std::string key;    // the leaf's path: "terminal.dh_m", "warnings[0]"
  std::string value;  // its text, not yet escaped
};

// Every leaf of `j` in document order (nlohmann's: keys sorted), its key the path from
// `prefix` (members joined by '.', array elements as "[i]"). A number is written in
// nlohmann's shortest round-trip form, the same text summary.json holds, so the table
// shows the file's numbers exactly; a string as itself; true, false, null; an empty object
// or array as "{}" or "[]". A scalar `j` is one row keyed `prefix`.
std::vector<JsonRow> FlattenJson(const nlohmann::json& j, std::string_view prefix = "");

}  // namespace vtol::report
