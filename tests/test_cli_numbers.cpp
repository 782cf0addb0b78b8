// Hostile numbers on the command line (issue 17): every floating-point option of every
// command refuses NaN and infinities, --jobs is 1 or more, the scene options are checked as
// their scene keys (with the cap on log rows), and render --samples accepts what its help says.
// Each refusal is exit code 2, names the option and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

// A NaN once went through the range checks of --dt (to an exit 1 in vector::reserve), of
// compare --step (a hang) and of --lag and gains --at (exit 0): every command runs under a
// timeout here so that a regression fails instead of hanging.
const std::string kTimeout = "timeout 60 ";

// The lines of `text` that match `pattern`, its first group each.
std::vector<std::string> Matches(const std::string& text, const std::regex& pattern) {
  std::vector<std::string> found;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, pattern)) found.push_back(m[1]);
  }
  return found;
}

// The commands `vtolsim --help` lists.
std::vector<std::string> Commands() {
  const auto help = RunVtolsim("--help");
  const std::string list = help.output.substr(help.output.find("Subcommands:"));
  return Matches(list, std::regex(R"(^  ([a-z0-9-]+)  )"));
}

// The options of `vtolsim COMMAND` whose --help gives them the type `type` ("--dt FLOAT").
std::vector<std::string> OptionsOfType(const std::string& command, const std::string& type) {
  return Matches(RunVtolsim(command + " --help").output,
                 std::regex(R"(^\s+(?:-\w,)?(--[a-z0-9-]+) )" + type + R"(\b)"));
}

// Arguments that make `command` otherwise valid, so that `option` is what is refused: its
// required positional, an output directory inside `tmp`, and what `option` needs beside it.
// A log that does not exist for render: the option must be refused before the log is read.
std::string ValidArguments(const std::string& command, const std::string& option,
                           const fs::path& tmp) {
  const std::string out = " --out " + (tmp / "out").string();
  if (command == "run" || command == "compare") {
    return ScenePath("run10-nominal.toml") + " --no-plots" + out;
  }
  if (command == "sweep") return (DataDir() / "studies/mc1000.toml").string() + " --no-plots" + out;
  if (command == "render") {
    return (tmp / "no-such-run").string() + " --frames " + (tmp / "out").string();
  }
  if (command == "linearize") {
    return ScenePath("run10-nominal.toml") + out + (option == "--fpm" ? " --kts 40" : "");
  }
  if (command == "trim" && option != "--kts") return "--kts 40";
  return "";
}

TEST(CliNumbers, EveryFloatingPointOptionRefusesNanAndInfinities) {
  std::size_t tested = 0;
  for (const std::string& command : Commands()) {
    for (const std::string& option : OptionsOfType(command, "FLOAT")) {
      for (const char* value : {"nan", "inf", "-inf", "1e999"}) {
        TempDir tmp;
        const std::string args = command + " " + ValidArguments(command, option, tmp.path()) + " " +
                                 option + "=" + value;
        const auto r = RunVtolsim(args, kTimeout);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find(option + ": "), std::string::npos) << args << "\n" << r.output;
        EXPECT_NE(r.output.find("is not a finite number"), std::string::npos) << args << "\n"
                                                                              << r.output;
        EXPECT_FALSE(fs::exists(tmp.path() / "out")) << args;
      }
      ++tested;
    }
  }
  // run and table4: --dt, --lag; compare: --step, --time-step, --dt, --lag; gains --at;
  // trim and linearize: --kts, --fpm (trim --disk-area, linearize --at-x); render: --fps,
  // --start-x, --end-x. Fewer means the help's format changed, not that the options went.
  EXPECT_GE(tested, 18u);
}

TEST(CliNumbers, JobsMustBeOneOrMore) {
  std::size_t tested = 0;
  for (const std::string& command : Commands()) {
    const auto options = OptionsOfType(command, "INT");
    if (std::find(options.begin(), options.end(), "--jobs") == options.end()) continue;
    for (const char* value : {"0", "-1", "100000"}) {
      TempDir tmp;
      const std::string args =
          command + " " + ValidArguments(command, "--jobs", tmp.path()) + " --jobs=" + value;
      const auto r = RunVtolsim(args, kTimeout);
      EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;  // 0 and -1 meant one per core
      EXPECT_NE(r.output.find("--jobs: "), std::string::npos) << args << "\n" << r.output;
      EXPECT_NE(r.output.find("give 1 to 1024, or leave out --jobs for one per core"),
                std::string::npos)
          << r.output;
      EXPECT_FALSE(fs::exists(tmp.path() / "out")) << args;
    }
    ++tested;
  }
  EXPECT_EQ(tested, 2u);  // table4, sweep
  const auto one = RunVtolsim("table4 --jobs 1", kTimeout);
  EXPECT_EQ(one.exit_code, 0) << one.output;
}

// `run SCENE OPTION VALUE` and `run SCENE --set KEY=VALUE` end alike: the option is a setting
// of the key, with the key's range and the scene's limits, and its refusal names the option.
void ExpectCheckedAsTheKey(const std::string& option, const std::string& key,
                           const std::string& value, const std::string& more = "") {
  TempDir tmp;
  const std::string scene = ScenePath("run10-nominal.toml") + " --no-plots " + more;
  const auto by_option = RunVtolsim(
      "run " + scene + " " + option + " " + value + " --out " + (tmp.path() / "a").string(),
      kTimeout);
  const auto by_set = RunVtolsim(
      "run " + scene + " --set " + key + "=" + value + " --out " + (tmp.path() / "b").string(),
      kTimeout);
  EXPECT_EQ(by_option.exit_code, by_set.exit_code) << option << " " << value << "\n"
                                                   << by_option.output << "\n"
                                                   << by_set.output;
  if (by_set.exit_code != 2) return;
  // The same message after the origin each names: "--dt 0: 'sim.dt_s' ...".
  const std::string set_origin = "--set " + key + "=" + value + ": ";
  const auto at = by_set.output.find(set_origin);
  ASSERT_NE(at, std::string::npos) << by_set.output;
  const std::string reason = by_set.output.substr(at + set_origin.size());
  EXPECT_NE(by_option.output.find(option + " "), std::string::npos) << by_option.output;
  EXPECT_NE(by_option.output.find(reason), std::string::npos)
      << "option: " << by_option.output << "\nsetting: " << by_set.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "a"));
}

TEST(CliNumbers, SceneOptionsAreCheckedAsTheirScenesKeys) {
  // --dt 1e-6 was let through by the option's own range: 6e8 steps, about 18 GB of log.
  ExpectCheckedAsTheKey("--dt", "sim.dt_s", "1e-06");
  const auto r = RunVtolsim("run " + ScenePath("run10-nominal.toml") + " --no-plots --dt 1e-6");
  EXPECT_NE(r.output.find("--dt 1e-06: 'sim.dt_s': max_time_s / dt_s = 6e+08 steps, more than "
                          "the 4000000 a run may log: raise dt_s or lower max_time_s"),
            std::string::npos)
      << r.output;
  ExpectCheckedAsTheKey("--dt", "sim.dt_s", "0");
  ExpectCheckedAsTheKey("--dt", "sim.dt_s", "0.2");
  // The key allows (0, 10]; the option once allowed [0.001, 10] only.
  ExpectCheckedAsTheKey("--lag", "sim.lag_time_constant_s", "0.0005", "--model point-mass-lag");
  ExpectCheckedAsTheKey("--lag", "sim.lag_time_constant_s", "0");
  ExpectCheckedAsTheKey("--lag", "sim.lag_time_constant_s", "11");
  // An option wins over a --set of its key, as the later of two settings would.
  TempDir tmp;
  const auto both =
      RunVtolsim("run " + ScenePath("run10-nominal.toml") +
                 " --no-plots --dt 0.1 --set sim.dt_s=1e-6 --out " + (tmp.path() / "o").string());
  EXPECT_EQ(both.exit_code, 0) << both.output;
  EXPECT_NE(ReadFile(tmp.path() / "o/scene.toml").find("dt_s = 0.1\n"), std::string::npos);
}

TEST(CliNumbers, RenderSamplesAcceptWhatTheHelpSays) {
  const auto help = RunVtolsim("render --help");
  if (help.exit_code != 0) GTEST_SKIP() << "built without the renderer";
  // OSMesa's llvmpipe draws at most 4 samples; the help once offered up to 16.
  EXPECT_NE(help.output.find("--samples INT:INT in [1 - 4]"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("Samples per pixel, 1 to 4"), std::string::npos) << help.output;
  TempDir tmp;
  const std::string render = "render " + (tmp.path() / "no-such-run").string() + " --frames " +
                             (tmp.path() / "out").string() + " --samples ";
  for (const char* refused : {"0", "5", "16"}) {
    const auto r = RunVtolsim(render + refused, kTimeout);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--samples: Value " + std::string(refused) + " not in range 1 to 4"),
              std::string::npos)
        << r.output;
  }
  // An accepted count gets as far as the log, which is missing.
  const auto four = RunVtolsim(render + "4", kTimeout);
  EXPECT_EQ(four.exit_code, 2) << four.output;
  EXPECT_NE(four.output.find("no-such-run"), std::string::npos) << four.output;
  EXPECT_FALSE(fs::exists(tmp.path() / "out"));
}

}  // namespace
}  // namespace vtol::test
