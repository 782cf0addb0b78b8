#include "base/data_dir.h"

#include <cstdlib>

#include "base/executables.h"

namespace vtol::base {

std::filesystem::path ShippedDataDir() {
  return SiblingExecutable("").parent_path().parent_path() / "share" / "vtolsim";
}

std::filesystem::path DefaultDataDir() {
  if (const char* env = std::getenv("VTOLSIM_DATA"); env && *env) return env;
  return ShippedDataDir();
}

}  // namespace vtol::base
