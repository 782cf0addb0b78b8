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
  explicit TomlSection(std::string header) : header_(std::move(header)) {}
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
  std::string Text() const { return (header_.empty() ? "" : "\n[" + header_ + "]\n") + lines_; }

 private:
  TomlSection& Line(const std::string& key, const std::string& value) {
    lines_ += key + " = " + value + "\n";
    return *this;
  }
  std::string header_, lines_;
};

// The numeric keys of `section`, in the order of scene_schema.h.
TomlSection Numbers(TomlSection section, std::string_view name, const sim::SceneDef& d) {
  for (const SceneNumber& k : SceneNumbers()) {
    if (k.section == name) section.Add(std::string(k.key), *k.Get(d));
  }
  return section;
}

}  // namespace

std::string FormatResolvedScene(const sim::SceneDef& scene,
                                const guidance::SynthesisWeights& weights) {
  // Table 2's weights where the scene does not override them: every key gets a value.
  sim::SceneDef d = scene;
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
  sections.push_back(Numbers(TomlSection("initial"), "initial", d));
  sections.push_back(Numbers(TomlSection("wind"), "wind", d));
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
      "# tables) flies the same run again.\n";
  for (const TomlSection& section : sections) text += section.Text();
  return text;
}

}  // namespace vtol::io
