#include "cli/common.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "base/checked_file.h"
#include "base/data_dir.h"
#include "base/excerpt.h"
#include "base/input_error.h"
#include "base/output_errors.h"
#include "base/temporaries.h"
#include "cli/commands.h"
#include "io/scene_file.h"
#include "io/scene_schema.h"

namespace vtol::cli {
namespace {

// The interval a numeric scene key must lie in, as the reader checks it: "(0, 0.1]".
std::string KeyRange(std::string_view name) {
  for (const io::SceneNumber& k : io::SceneNumbers()) {
    if (k.Name() == name) return k.range.Text();
  }
  return "?";
}

// Gives every floating-point option of `app` and of its subcommands the FiniteNumber() check:
// one check, which no option added later can miss. CLI11 names the type of every float, and
// of a list or an optional of them, FLOAT. It goes first, before an option's own range, so
// that every non-finite number gets the one message: CLI11 puts a transform in front of the
// checks (this one changes nothing).
void RefuseNonFiniteNumbers(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_name().rfind("FLOAT", 0) == 0) {
      option->transform(FiniteNumber().non_modifying());
    }
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    RefuseNonFiniteNumbers(*sub);
  }
}

// The message of a command line that does not parse. A first word that is no command is
// said to be one (CLI11 says "A subcommand is required"); CLI11's own messages quote the
// arguments, which may be megabytes long, so they are cut to an excerpt.
std::string ParseErrorMessage(CLI::App& app, const CLI::ParseError& e) {
  const std::vector<std::string> rest = app.remaining();
  if (app.get_subcommands().empty() && !rest.empty() && !rest.front().empty() &&
      rest.front().front() != '-') {
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      names += fmt::format("{}{}", names.empty() ? "" : ", ", sub->get_name());
    }
    return fmt::format(
        "{} is not a vtolsim command (the commands: {})\nRun vtolsim --help for "
        "what each does.",
        base::QuotedExcerpt(rest.front()), names);
  }
  return fmt::format("{}\nRun with --help for more information.", base::Excerpt(e.what(), 300));
}

}  // namespace

CLI::Validator FiniteNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        // Not a number at all: the option's conversion says so.
        if (!CLI::detail::lexical_cast(text, value)) return {};
        if (std::isfinite(value)) return {};
        return fmt::format("{} is not a finite number (NaN and infinities are refused)",
                           base::Excerpt(text));
      },
      "", "FINITE");
}

void JobsOption::AddTo(CLI::App* cmd) {
  cmd->add_option("--jobs,-j", count,
                  fmt::format("Parallel runs, 1 to {} (default: one per core)", kMaxJobs))
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            long long n = 0;
            if (!CLI::detail::lexical_cast(text, n)) return {};  // the conversion says so
            if (n >= 1 && n <= kMaxJobs) return {};
            return fmt::format(
                "{} parallel runs: give 1 to {}, or leave out --jobs for one per core",
                base::Excerpt(text), kMaxJobs);
          },
          "", "JOBS"));
}

void SceneOverrides::AddTo(CLI::App* cmd, bool with_model) {
  cmd->add_option("--set", settings,
                  "Override any scene key, KEY=VALUE with the scene file's dotted key: "
                  "--set initial.altitude_offset_m=50 --set aero.trim_velocity=air (checked "
                  "as in the file; `vtolsim scene-keys` lists the numeric keys)")
      ->allow_extra_args(false);
  if (with_model) {
    cmd->add_option("--model", model,
                    "Plant: 'rigid' (ODE body, FCS, near-trim aero; default), 'point-mass' "
                    "(eqs. 1-3, velocity = command) or 'point-mass-lag'")
        ->check(CLI::IsMember({"rigid", "point-mass", "point-mass-lag"}));
  }
  // --lag and --dt are checked as the scene's keys, by the reader (Settings()).
  cmd->add_option("--lag", lag_s,
                  fmt::format("Time constant of the point-mass-lag model [s], in {} (default 1; "
                              "sets sim.lag_time_constant_s)",
                              KeyRange("sim.lag_time_constant_s")));
  cmd->add_option("--trim-velocity", trim_velocity,
                  "Velocity resolved into U_o, W_o (eqs. 24-25): 'inertial' (the report's "
                  "literal reading, default) or 'air' (wind counted once)")
      ->check(CLI::IsMember({"inertial", "air"}));
  cmd->add_option("--schedule", schedule,
                  "Approach guidance: 'table3' (the stored quantities) or 'synthesized' "
                  "(Riccati gains on the nominal of Figure 5)")
      ->check(CLI::IsMember({"table3", "synthesized"}));
  cmd->add_option("--stop", stop,
                  "Where the run ends: 'start-flare' (x = stop_x_m) or 'touchdown' (landed, at "
                  "rest)")
      ->check(CLI::IsMember({"start-flare", "touchdown"}));
  cmd->add_option("--dt", dt_s,
                  fmt::format("Override the scene's fixed step [s], in {}, and sim.max_time_s / "
                              "dt at most {:.0f} steps (sets sim.dt_s)",
                              KeyRange("sim.dt_s"), sim::kMaxLogRows));
}

std::vector<io::SceneSetting> SceneOverrides::Settings() const {
  std::vector<io::SceneSetting> out = io::SetOptions(settings);
  const auto add = [&](const char* option, const char* key, const std::string& value) {
    if (value.empty()) return;
    out.push_back(
        {fmt::format("{}={}", key, value), fmt::format("{} {}", option, base::Excerpt(value))});
  };
  // The shortest text that reads back as the same double, which TOML reads as a number.
  const auto number = [](const std::optional<double>& v) {
    return v ? fmt::format("{}", *v) : std::string();
  };
  add("--trim-velocity", "aero.trim_velocity", trim_velocity);
  add("--model", "sim.model", model);
  add("--lag", "sim.lag_time_constant_s", number(lag_s));
  add("--dt", "sim.dt_s", number(dt_s));
  add("--schedule", "guidance.schedule", schedule);
  add("--stop", "sim.stop", stop);
  return out;
}

void DataOption::AddTo(CLI::App* cmd) {
  cmd->add_option(
      "--data", dir,
      "Directory holding vehicles/, tables/ and scenes/ (default: $VTOLSIM_DATA, else the "
      "data installed with vtolsim, share/vtolsim beside its bin/)");
}

std::filesystem::path DataOption::Resolve() const {
  return dir.empty() ? base::DefaultDataDir() : std::filesystem::path(dir);
}

void OutputOptions::AddTo(CLI::App* cmd) {
  cmd->add_flag("--force", force,
                "Write into a directory vtolsim did not write, replacing files of the same "
                "name there (never deletes anything vtolsim did not write)");
}

FileTarget::FileTarget(const std::filesystem::path& file, base::OutputSet* set,
                       base::OutputPolicy policy) {
  namespace fs = std::filesystem;
  if (set) {
    std::error_code error;
    const fs::path inside = fs::weakly_canonical(fs::absolute(file), error)
                                .lexically_relative(fs::weakly_canonical(fs::absolute(set->dir())));
    if (!error && !inside.empty() && *inside.begin() != ".." && inside != ".") {
      path_ = set->Stage(inside.generic_string());
      return;
    }
  }
  own_.emplace(file, policy);
  path_ = own_->temp_path();
}

void FileTarget::Check() const {
  if (own_) own_->Check();
}

void FileTarget::Commit() {
  if (own_) own_->Commit();
}

JsonFile::JsonFile(const std::string& path, base::OutputPolicy policy) : path_(path) {
  if (!path_.empty()) out_.emplace(path_, nullptr, policy);
}

void JsonFile::Write(const nlohmann::json& j) {
  if (!out_) return;
  base::WriteWholeFile(out_->path(), j.dump(2) + "\n");
  out_->Commit();
  fmt::print("wrote {}\n", path_);
}

std::filesystem::path DefaultOutputDir(const std::string& prefix, const sim::SceneDef& scene,
                                       const std::filesystem::path& scene_file) {
  const std::string& n = scene.name;
  const bool control = std::any_of(
      n.begin(), n.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
  if (n.empty() || n.size() > 200 || n.front() == '.' || n.front() == '-' ||
      n.find('/') != std::string::npos || control) {
    throw InputError(scene_file, 0,
                     fmt::format("name = \"{}\" cannot name the default output directory "
                                 "{}<name>: a name is a label, used as a directory only when it "
                                 "is one safe path component (no '/', not empty, not starting "
                                 "with '.' or '-'); give --out DIR, or another name",
                                 base::Excerpt(n), prefix));
  }
  return prefix + n;
}

int RunApp(CLI::App& app, int argc, char** argv, const int& exit_code) {
  RefuseNonFiniteNumbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version end parsing as CLI11 "errors" of exit code 0.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    PrintError(ParseErrorMessage(app, e));
    return kExitBadInput;
  }
  // A failure caused by a signal's cleanup (a write into a removed temporary) must not end
  // the process with its own exit code: wait for the cleanup, which ends it by the signal.
  base::WaitForSignalCleanup();
  return exit_code;
}

int ExitCodeOf(const std::vector<sim::RunStatus>& statuses) {
  int code = kExitOk;
  for (sim::RunStatus s : statuses) {
    if (sim::Succeeded(s)) continue;
    if (!sim::IsLandingOutcome(s)) return kExitFailure;
    code = kExitNotLanded;
  }
  return code;
}

void PrintError(std::string_view message) {
  fmt::print(stderr, "{}{}\n", kErrorPrefix, message);
}

int Guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    PrintError(e.what());
    return kExitBadInput;
  } catch (const base::OutputRefused& e) {
    PrintError(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    // A failure (exit 1) is told from bad input by its exit code, not by another prefix.
    PrintError(e.what());
    return kExitFailure;
  }
}

}  // namespace vtol::cli
