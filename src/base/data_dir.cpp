#include "base/data_dir.h"

#include <cstdlib>

#include "base/executables.h"

namespace vtol::base {

namespace {

std::filesystem::path& ShippedDataDirSet() {
  static std::filesystem::path dir;
  return dir;
}

}  // namespace

std::filesystem::path ShippedDataDir() {
  if (!ShippedDataDirSet().empty()) return ShippedDataDirSet();
  return SiblingExecutable("").parent_path().parent_path() / "share" / "vtolsim";
}

void SetShippedDataDir(const std::filesystem::path& dir) { ShippedDataDirSet() = dir; }

std::filesystem::path DefaultDataDir() {
  if (const char* env = std::getenv("VTOLSIM_DATA"); env && *env) return env;
  return ShippedDataDir();
}

}  // namespace vtol::base
