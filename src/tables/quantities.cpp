#include "tables/quantities.h"

#include <algorithm>

#include "base/csv.h"
#include "base/input_error.h"

namespace vtol::tables {

std::map<std::string, double> ReadQuantities(const std::filesystem::path& path,
                                             const std::vector<QuantitySpec>& specs) {
  const base::CsvFile csv = base::ReadCsv(path, "table file");
  base::RequireHeader(csv, {"quantity", "value", "unit"});
  std::map<std::string, double> values;
  for (const base::CsvRow& row : csv.rows) {
    const std::string name(row.fields[0]);
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&](const QuantitySpec& s) { return s.name == name; });
    if (spec == specs.end()) throw InputError(path, row.line, "unknown quantity '" + name + "'");
    if (row.fields[2] != spec->unit) {
      throw InputError(path, row.line,
                       "quantity '" + name + "' must be in '" + spec->unit + "', found '" +
                           std::string(row.fields[2]) + "'");
    }
    if (values.count(name)) throw InputError(path, row.line, "quantity '" + name + "' repeated");
    values[name] = base::ParseNumber(csv, row, 1);
  }
  for (const QuantitySpec& spec : specs) {
    if (!values.count(spec.name)) {
      throw InputError(path, 0, "missing quantity '" + spec.name + "'");
    }
  }
  return values;
}

}  // namespace vtol::tables
