// One error prefix for every command and both programs (cli/common.h, PrintError).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "helpers.h"

namespace vtol::test {
namespace {

TEST(CliMessages, EveryCommandReportsAnErrorWithTheOnePrefix) {
  TempDir tmp;
  const std::string missing = (tmp.path() / "missing").string();
  const std::string scene = ScenePath("run10-nominal.toml");
  // Each a refusal of its own kind: CLI11's parse errors, InputError, base::OutputRefused,
  // and the renderer's, which is a program of its own.
  const std::vector<std::string> refused = {
      "",
      "nosuchcommand",
      "run " + scene + " --no-such-option",
      "run " + missing + ".toml",
      "run " + scene + " --set sim.dt_s=-1",
      "table4 --scenes " + missing,
      "compare " + missing + ".toml",
      "sweep " + missing + ".toml --out " + missing,
      "merge " + missing + " " + missing + "-a",
      "gains --at -100",
      "trim --kts 500",
      "linearize " + scene + " --at-x 1e9",
      "plot " + missing,
      "scene-keys --bogus",
      "render " + missing + " --video " + missing + ".mp4",
      "render " + missing,
      "render " + missing + " --fps 0",
  };
  for (const std::string& args : refused) {
    const auto r = RunVtolsim(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    const std::vector<std::string> lines = Lines(r.output);
    ASSERT_FALSE(lines.empty()) << args;
    // The error is the first thing said, once, with the prefix every command uses.
    EXPECT_EQ(lines.front().rfind("vtolsim: error: ", 0), 0u) << args << "\n" << r.output;
    EXPECT_EQ(Count(r.output, "vtolsim: error: "), 1u) << args << "\n" << r.output;
    EXPECT_EQ(r.output.find("failed:"), std::string::npos) << args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace vtol::test
