#include "study/spec.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "base/checked_file.h"
#include "base/excerpt.h"
#include "base/input_error.h"
#include "io/scene_schema.h"
#include "io/toml_text.h"

namespace vtol::study {
namespace {

namespace fs = std::filesystem;

// The largest study: a case count beyond it is a typo, not a plan.
constexpr std::uint64_t kMaxCases = 100'000'000;

int LineOf(const toml::node& n) {
  return static_cast<int>(n.source().begin.line);
}

class SpecReader {
 public:
  explicit SpecReader(const fs::path& path) : path_(path) {}

  [[noreturn]] void Fail(const toml::node& n, const std::string& what) const {
    throw InputError(path_, LineOf(n), what);
  }

  double Number(const toml::node& n, const std::string& what) const {
    double v = 0;
    if (const auto i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (const auto f = n.as_floating_point()) {
      v = f->get();
    } else {
      Fail(n, what + " must be a number");
    }
    if (!std::isfinite(v)) Fail(n, what + " must be finite");
    return v;
  }

  double Field(const toml::table& t, const toml::node& owner, const std::string& key,
               const std::string& field) const {
    const toml::node* n = t.get(field);
    if (!n) Fail(owner, base::QuotedExcerpt(key) + " needs " + field);
    return Number(*n, base::QuotedExcerpt(key) + "." + field);
  }

  // A numeric scene key, not yet used in the spec.
  void CheckKey(const std::string& key, const toml::node& n) {
    if (!io::IsNumericSceneKey(key))
      Fail(n, base::QuotedExcerpt(key) + " is not a numeric scene key (see vtolsim scene-keys)");
    if (!used_.insert(key).second) Fail(n, base::QuotedExcerpt(key) + " is varied twice");
  }

  Distribution ReadDistribution(const std::string& key, const toml::node& n) const {
    const toml::table* t = n.as_table();
    if (!t)
      Fail(n,
           base::QuotedExcerpt(key) + " must be a table, { dist = \"normal\", mean = 0, sd = 1 }");
    const toml::node* dist = t->get("dist");
    const auto name = dist && dist->as_string() ? dist->as_string()->get() : std::string();
    Distribution d;
    if (name == "uniform") {
      d = MakeUniform(Field(*t, n, key, "low"), Field(*t, n, key, "high"));
    } else if (name == "normal") {
      d = MakeNormal(Field(*t, n, key, "mean"), Field(*t, n, key, "sd"));
    } else if (name == "truncated-normal") {
      d = MakeTruncatedNormal(Field(*t, n, key, "mean"), Field(*t, n, key, "sd"),
                              Field(*t, n, key, "low"), Field(*t, n, key, "high"));
    } else if (name == "choice") {
      const toml::node* values = t->get("values");
      if (!values || !values->as_array())
        Fail(n, base::QuotedExcerpt(key) + " needs values = [...]");
      std::vector<double> list;
      for (const toml::node& v : *values->as_array())
        list.push_back(Number(v, base::QuotedExcerpt(key)));
      d = MakeChoice(std::move(list));
    } else {
      Fail(n, base::QuotedExcerpt(key) +
                  ".dist must be \"uniform\", \"normal\", \"truncated-normal\" or "
                  "\"choice\"");
    }
    try {
      ValidateDistribution(d, base::QuotedExcerpt(key));
    } catch (const InputError& e) {
      Fail(n, e.what());
    }
    return d;
  }

  std::vector<double> ReadGridValues(const std::string& key, const toml::node& n) const {
    const toml::table* t = n.as_table();
    if (!t)
      Fail(n, base::QuotedExcerpt(key) +
                  " must be a table, { values = [...] } or { from, to, steps }");
    std::vector<double> values;
    if (const toml::node* list = t->get("values")) {
      if (!list->as_array() || list->as_array()->empty()) {
        Fail(n, base::QuotedExcerpt(key) + ".values must be a list of numbers");
      }
      for (const toml::node& v : *list->as_array())
        values.push_back(Number(v, base::QuotedExcerpt(key)));
      return values;
    }
    const double from = Field(*t, n, key, "from"), to = Field(*t, n, key, "to");
    const double steps = Field(*t, n, key, "steps");
    if (steps < 1 || steps != std::floor(steps) || steps > 1e6) {
      Fail(n, base::QuotedExcerpt(key) + ".steps must be a whole number from 1 to 1000000");
    }
    if (steps > 1 && !(from < to)) Fail(n, base::QuotedExcerpt(key) + ": from must be below to");
    const auto count = static_cast<std::size_t>(steps);
    // Endpoints exact; the points between evenly spaced, as from + i * spacing, so that a
    // whole-number spacing gives whole numbers (seeds 1 to 500 are 1, 2, ... 500).
    const double spacing = count > 1 ? (to - from) / static_cast<double>(count - 1) : 0;
    for (std::size_t i = 0; i < count; ++i) {
      values.push_back(i + 1 == count && count > 1 ? to : from + static_cast<double>(i) * spacing);
    }
    return values;
  }

 private:
  const fs::path& path_;
  std::set<std::string> used_;
};

}  // namespace

StudySpec LoadStudySpec(const fs::path& path) {
  return ParseStudySpec(base::ReadWholeFile(path, "study spec"), path);
}

StudySpec ParseStudySpec(std::string_view text, const fs::path& path) {
  const toml::table root = io::ParseTomlText(text, path);
  SpecReader reader(path);
  StudySpec spec;
  spec.path = path;
  for (auto&& [key, node] : root) {
    const std::string k(key.str());
    if (k != "base" && k != "runs" && k != "seed" && k != "vary" && k != "grid" &&
        k != "envelope") {
      reader.Fail(node, base::QuotedExcerpt(k) +
                            " unknown key (base, runs, seed, [vary], [grid], [envelope])");
    }
  }
  const toml::node* base = root.get("base");
  if (!base || !base->as_string()) throw InputError(path, 0, "needs base = \"SCENE.toml\"");
  spec.base = fs::path(base->as_string()->get());
  if (spec.base.is_relative()) spec.base = path.parent_path() / spec.base;
  if (const toml::node* runs = root.get("runs")) {
    const auto i = runs->as_integer();
    if (!i || i->get() < 1) reader.Fail(*runs, "'runs' must be a whole number >= 1");
    spec.runs = static_cast<std::uint64_t>(i->get());
  }
  if (const toml::node* seed = root.get("seed")) {
    const auto i = seed->as_integer();
    if (!i || i->get() < 0) reader.Fail(*seed, "'seed' must be a whole number >= 0");
    spec.seed = static_cast<std::uint64_t>(i->get());
  }
  if (const toml::node* grid = root.get("grid")) {
    if (!grid->as_table()) reader.Fail(*grid, "'grid' must be a table, [grid]");
    for (auto&& [key, node] : *grid->as_table()) {
      const std::string k(key.str());
      reader.CheckKey(k, node);
      spec.grid.push_back({k, reader.ReadGridValues(k, node)});
    }
  }
  if (const toml::node* vary = root.get("vary")) {
    if (!vary->as_table()) reader.Fail(*vary, "'vary' must be a table, [vary]");
    if (!spec.runs && !vary->as_table()->empty()) {
      reader.Fail(*vary, "[vary] draws `runs` cases: say how many (runs = N)");
    }
    for (auto&& [key, node] : *vary->as_table()) {
      const std::string k(key.str());
      reader.CheckKey(k, node);
      spec.vary.push_back({k, reader.ReadDistribution(k, node)});
    }
  }
  if (const toml::node* envelope = root.get("envelope")) {
    const toml::table* t = envelope->as_table();
    if (!t) reader.Fail(*envelope, "'envelope' must be a table, [envelope]");
    for (auto&& [key, node] : *t) {
      if (key.str() != "step_m") reader.Fail(node, "[envelope] has only step_m");
      spec.envelope_step_m = reader.Number(node, "[envelope] step_m");
      if (!(spec.envelope_step_m >= 1 && spec.envelope_step_m <= 10000)) {
        reader.Fail(node, "[envelope] step_m must be from 1 to 10000 m");
      }
    }
  }
  if (spec.grid.empty() && spec.vary.empty()) {
    throw InputError(path, 0, "nothing is varied: give [vary] (with runs) or [grid]");
  }
  // The count, checked before it can overflow.
  const auto too_many = [&] {
    return InputError(path, 0, fmt::format("more than {} cases: a typo, not a plan?", kMaxCases));
  };
  std::uint64_t cases = spec.runs.value_or(1);
  if (cases > kMaxCases) throw too_many();
  for (const GridKey& g : spec.grid) {
    if (g.values.size() > kMaxCases / cases) throw too_many();
    cases *= g.values.size();
  }
  return spec;
}

std::uint64_t CaseCount(const StudySpec& spec) {
  std::uint64_t cases = spec.runs.value_or(1);
  for (const GridKey& g : spec.grid) cases *= g.values.size();
  return cases;
}

std::vector<CaseValue> CaseValues(const StudySpec& spec, std::uint64_t case_index) {
  // Cases run through the grid points slowest and the Monte Carlo runs fastest; the last
  // grid key varies fastest among the grid's.
  std::vector<CaseValue> values(spec.grid.size());
  std::uint64_t point = case_index / spec.runs.value_or(1);
  for (std::size_t g = spec.grid.size(); g-- > 0;) {
    const auto& v = spec.grid[g].values;
    values[g] = {spec.grid[g].key, v[point % v.size()]};
    point /= v.size();
  }
  // The draws depend on (seed, case) only: not on the other cases, threads or shards.
  const CaseStream stream(spec.seed, case_index);
  for (std::size_t k = 0; k < spec.vary.size(); ++k) {
    values.push_back({spec.vary[k].key, Draw(spec.vary[k].distribution, stream, k)});
  }
  return values;
}

std::vector<std::string> CaseSettings(const std::vector<CaseValue>& values) {
  std::vector<std::string> settings;
  for (const CaseValue& v : values) settings.push_back(fmt::format("{}={}", v.key, v.value));
  return settings;
}

}  // namespace vtol::study
