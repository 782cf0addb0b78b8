#include "plot/run_limits.h"

#include <fmt/format.h>

#include "base/checked_file.h"
#include "base/input_error.h"
#include "io/toml_text.h"

namespace vtol::plot {
namespace {

std::optional<double> Number(const toml::table& root, const char* group, const char* key,
                             const std::filesystem::path& origin) {
  const toml::node_view<const toml::node> node = root["vehicle"][group][key];
  if (!node) return std::nullopt;
  const std::optional<double> value = node.value<double>();
  if (!value) {
    throw InputError(origin, 0, fmt::format("vehicle.{}.{} is not a number", group, key));
  }
  return value;
}

std::optional<Range> Limits(const toml::table& root, const char* group, const char* min_key,
                            const char* max_key, const std::filesystem::path& origin) {
  const std::optional<double> lo = Number(root, group, min_key, origin);
  const std::optional<double> hi = Number(root, group, max_key, origin);
  if (!lo || !hi) return std::nullopt;
  return Range{*lo, *hi};
}

}  // namespace

RunLimits ReadRunLimits(const std::filesystem::path& scene_toml) {
  const toml::table root =
      io::ParseTomlText(base::ReadWholeFile(scene_toml, "run's scene"), scene_toml);
  RunLimits limits;
  limits.collective_cm =
      Limits(root, "controls", "collective_min_cm", "collective_max_cm", scene_toml);
  limits.longitudinal_cm =
      Limits(root, "controls", "longitudinal_min_cm", "longitudinal_max_cm", scene_toml);
  limits.vxc_mps = Limits(root, "commands", "vxc_min_mps", "vxc_max_mps", scene_toml);
  limits.vzc_mps = Limits(root, "commands", "vzc_min_mps", "vzc_max_mps", scene_toml);
  return limits;
}

}  // namespace vtol::plot
