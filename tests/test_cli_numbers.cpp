// Hostile numbers on the command line (issue 17): every floating-point option of every
// command refuses NaN and infinities, and --jobs is 1 or more. Each refusal is exit code 2,
// names the option and writes nothing.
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

}  // namespace
}  // namespace vtol::test
