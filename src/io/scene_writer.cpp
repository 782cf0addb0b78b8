#include "io/scene_writer.h"

#include <fmt/format.h>

#include <vector>

#include "io/scene_file.h"
#include "io/scene_schema.h"

namespace vtol::io {

namespace {

// One TOML table's lines, in the order the reader documents them. Numbers are printed
// shortest-round-trip, so that reading them back gives the same doubles.
class TomlSection {
 public:
  explicit TomlSection(std::string header, bool array_entry = false)
      : header_(std::move(header)), array_entry_(array_entry) {}
  TomlSection& Add(const std::string& key, double v) { return Line(key, fmt::format("{}", v)); }
  TomlSection& Add(const std::string& key, const std::string& v) {
    // A TOML basic string on one line: any text reads back as it was (a multi-line or
    // literal string would trim a leading newline or end at a quote run).
    std::string quoted = "\"";
    for (const unsigned char c : v) {
      if (c == '"' || c == '\\') {
        quoted += '\\';
        quoted += static_cast<char>(c);
      } else if (c < 0x20 || c == 0x7f) {
        quoted += fmt::format("\\u{:04X}", c);
      } else {
        quoted += static_cast<char>(c);
      }
    }
    return Line(key, quoted + "\"");
  }
  TomlSection& Add(const std::string& key, const char* v) { return Add(key, std::string(v)); }
  // A list of numbers, or (rows > 1) a list of `rows` lists.
  TomlSection& Add(const std::string& key, const std::vector<double>& v, std::size_t rows = 1) {
    const std::size_t per_row = rows ? v.size() / rows : 0;
    std::string text = rows > 1 ? "[" : "";
    for (std::size_t r = 0; r < rows; ++r) {
      std::string row = "[";
      for (std::size_t i = 0; i < per_row; ++i) {
        row += fmt::format("{}{}", i ? ", " : "", v[r * per_row + i]);
      }
      text += (r ? ", " : "") + row + "]";
    }
    return Line(key, rows > 1 ? text + "]" : text);
  }
  std::string Text() const {
    if (header_.empty()) return lines_;
    return (array_entry_ ? "\n[[" + header_ + "]]\n" : "\n[" + header_ + "]\n") + lines_;
  }

 private:
  TomlSection& Line(const std::string& key, const std::string& value) {
    lines_ += key + " = " + value + "\n";
    return *this;
  }
  std::string header_, lines_;
  bool array_entry_ = false;
};

// The numeric keys of `section` the scene has a value for, in the order of scene_schema.h.
TomlSection Numbers(TomlSection section, std::string_view name, const sim::SceneDef& d) {
  for (const SceneNumber& k : SceneNumbers()) {
    if (k.section != name) continue;
    // A glide given as an angle is written as the angle (the reader derives the rate).
    if (k.Name() == "nominal.glide_vz_mps" && d.glide_path_deg) continue;
    if (const std::optional<double> v = k.Get(d)) section.Add(std::string(k.key), *v);
  }
  return section;
}

TomlSection WindSection(const sim::SceneDef& d) {
  TomlSection wind = Numbers(TomlSection("wind"), "wind", d);
  const sim::WindProfile& p = d.wind.profile;
  if (p.h_m.empty()) return wind;
  const std::size_t rows = p.x_m.empty() ? 1 : p.x_m.size();
  wind.Add("profile_h_m", p.h_m);
  if (!p.x_m.empty()) wind.Add("profile_x_m", p.x_m);
  return wind.Add("profile_wx_mps", p.wx_mps, rows).Add("profile_wz_mps", p.wz_mps, rows);
}

TomlSection GustSection(const sim::DiscreteGust& g) {
  TomlSection t("gust", true);
  t.Add("axis", g.axis == sim::DiscreteGust::Axis::kZ ? "z" : "x");
  const bool range = g.start == sim::DiscreteGust::Start::kRange;
  t.Add(range ? "start_x_m" : "start_t_s", g.start_at);
  t.Add(range ? "length_m" : "duration_s", g.length);
  return t.Add("amplitude_mps", g.amplitude_mps);
}

}  // namespace

std::string FormatResolvedScene(const sim::SceneDef& scene, const sim::SimModel& model) {
  // Table 2's weights where the scene does not override them: every key gets a value.
  const guidance::SynthesisWeights& weights = model.weights;
  sim::SceneDef d = scene;
  // Every number of the vehicle flown: the file's, with the scene's settings over them.
  const sim::SimModel flown = sim::WithVehicleSettings(model, scene.vehicle);
  const auto& vehicle_numbers = sim::VehicleNumbers();
  for (std::size_t i = 0; i < vehicle_numbers.size(); ++i) {
    d.vehicle.set[i] = vehicle_numbers[i].Get(flown);
  }
  auto& g = d.guidance;
  g.dz_f_m = g.dz_f_m.value_or(weights.dz_f_m);
  g.dz_0_m = g.dz_0_m.value_or(weights.dz_0_m);
  g.dvxc_0_mps = g.dvxc_0_mps.value_or(weights.dvxc_0_mps);
  g.dvzc_0_mps = g.dvzc_0_mps.value_or(weights.dvzc_0_mps);
  std::vector<TomlSection> sections;
  sections.push_back(TomlSection("")
                         .Add("name", d.name)
                         .Add("description", d.description)
                         .Add("run", d.report_run));
  sections.push_back(TomlSection("vehicle").Add("file", d.vehicle.file));
  for (std::size_t i = 0; i < vehicle_numbers.size(); ++i) {
    if (i > 0 && vehicle_numbers[i - 1].group == vehicle_numbers[i].group) continue;
    const std::string section = "vehicle." + std::string(vehicle_numbers[i].group);
    sections.push_back(Numbers(TomlSection(section), section, d));
  }
  sections.push_back(Numbers(TomlSection("initial"), "initial", d));
  sections.push_back(WindSection(d));
  for (const sim::DiscreteGust& gust : d.gusts) sections.push_back(GustSection(gust));
  TomlSection turbulence("turbulence");
  turbulence.Add("model", ToString(d.turbulence.model));
  if (d.turbulence.intensity) turbulence.Add("intensity", ToString(*d.turbulence.intensity));
  sections.push_back(Numbers(turbulence, "turbulence", d));
  sections.push_back(Numbers(TomlSection("navigation"), "navigation", d));
  sections.push_back(TomlSection("aero")
                         .Add("trim_velocity", ToString(d.aero.trim_velocity))
                         .Add("trim_force_mass", ToString(d.aero.trim_force_mass)));
  sections.push_back(
      Numbers(TomlSection("guidance").Add("schedule", ToString(g.schedule)), "guidance", d));
  sections.push_back(Numbers(TomlSection("nominal"), "nominal", d));
  sections.push_back(Numbers(
      TomlSection("sim").Add("stop", ToString(d.sim.stop)).Add("model", ToString(d.sim.model)),
      "sim", d));
  if (d.expect) {
    sections.push_back(TomlSection("expect")
                           .Add("dh_m", d.expect->dh_m)
                           .Add("dvx_mps", d.expect->dvx_mps)
                           .Add("dvz_mps", d.expect->dvz_mps));
  }
  std::string text =
      "# The fully resolved scene of this run, written by vtolsim: every key, defaults\n"
      "# included, command-line overrides applied. `vtolsim run` on this file (with the same\n"
      "# vehicle tables) flies the same run again.\n";
  for (const TomlSection& section : sections) text += section.Text();
  return text;
}

}  // namespace vtol::io
