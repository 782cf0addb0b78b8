// vtolsim scene-keys: every numeric scene key with its default and range, as the reader
// checks them (docs/SCENES.md explains each; docs/VEHICLES.md the vehicle's).
#include <fmt/core.h>

#include "cli/commands.h"
#include "cli/common.h"
#include "io/scene_file.h"
#include "io/vehicle_file.h"
#include "sim/vehicle_keys.h"

namespace vtol::cli {

void AddSceneKeysCommand(CLI::App& app, int* exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "scene-keys",
      "List every numeric scene key, tab-separated: key, default, range ('-' when the key "
      "has no default). A vehicle key's default is the default vehicle's (vehicles/yhc-1a.toml "
      "of the data directory)");
  auto data = std::make_shared<DataOption>();
  data->AddTo(cmd);
  cmd->callback([exit_code, data] {
    *exit_code = Guarded([&] {
      const sim::SimModel vehicle = io::LoadDefaultModel(data->Resolve());
      fmt::print("key\tdefault\trange\n");
      for (const io::SceneKey& k : io::SceneKeys()) {
        std::optional<double> fallback = k.fallback;
        for (const sim::VehicleNumber& v : sim::VehicleNumbers()) {
          if (k.name == "vehicle." + v.Name()) fallback = v.Get(vehicle);
        }
        fmt::print("{}\t{}\t{}{}, {}{}\n", k.name, fallback ? fmt::format("{}", *fallback) : "-",
                   k.lo_open ? "(" : "[", k.lo, k.hi, k.hi_open ? ")" : "]");
      }
      return kExitOk;
    });
  });
}

}  // namespace vtol::cli
