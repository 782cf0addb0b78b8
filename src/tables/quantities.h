// Tables of named scalar quantities ("quantity,value,unit"): Table 2.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace vtol::tables {

struct QuantitySpec {
  std::string name;
  std::string unit;  // must match the file's unit column exactly
};

// Reads the file and returns value by name. Every spec'd quantity must appear once with
// its unit; a quantity not in `specs` is an error. Errors name file and line.
std::map<std::string, double> ReadQuantities(const std::filesystem::path& path,
                                             const std::vector<QuantitySpec>& specs);

}  // namespace vtol::tables
