// Flies TR-64's Table 4 run 11 (the approach begun 50 m high) with the flight core, the
// YHC-1A read from its vehicle file, and prints the errors from the nominal at start-flare.
#include <vtolsim/io/vehicle_file.h>
#include <vtolsim/sim/run.h>

#include <cstdio>
#include <exception>

int main() {
  try {
    const vtol::sim::SimModel model = vtol::io::LoadDefaultModel(VTOLSIM_DATA_DIR);
    vtol::sim::SceneDef scene;  // the defaults: the nominal approach to start-flare
    scene.name = "high-start";
    scene.initial.altitude_offset_m = 50;  // as scenes/run11-high50.toml
    const vtol::sim::RunResult run = vtol::sim::RunScene(model, scene);
    const vtol::sim::TerminalErrors& e = run.terminal.errors;
    std::printf("%s after %ld steps: dh = %+.3f m, dVx = %+.3f m/s, dVz = %+.3f m/s\n",
                vtol::sim::ToString(run.status), run.steps, e.dh_m, e.dvx_mps, e.dvz_mps);
    return vtol::sim::Succeeded(run.status) ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fly_high_start: %s\n", e.what());
    return 1;
  }
}
