#include "report/json_rows.h"

namespace vtol::report {
namespace {

void Flatten(const nlohmann::json& j, const std::string& key, std::vector<JsonRow>* rows) {
  if (j.is_object() && !j.empty()) {
    for (const auto& [member, value] : j.items()) {
      Flatten(value, key.empty() ? member : key + "." + member, rows);
    }
  } else if (j.is_array() && !j.empty()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      Flatten(j[i], key + "[" + std::to_string(i) + "]", rows);
    }
  } else if (j.is_string()) {
    rows->push_back({key, j.get<std::string>()});
  } else {
    // Numbers, booleans, null, {} and []: as the file writes them. A string that is not
    // valid UTF-8 cannot be parsed from a file, so dump never throws here.
    rows->push_back({key, j.dump()});
  }
}

}  // namespace

std::vector<JsonRow> FlattenJson(const nlohmann::json& j, std::string_view prefix) {
  std::vector<JsonRow> rows;
  Flatten(j, std::string(prefix), &rows);
  return rows;
}

}  // namespace vtol::report
