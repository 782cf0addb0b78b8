// `vtolsim render RUN_A RUN_B --compare`: two runs in one frame, and its refusals (exit 2,
// one message, nothing written).
#include <gtest/gtest.h>

#include <cstdio>

#include "process_helpers.h"
#include "synthetic_log.h"
#include "test_util.h"

namespace vtol::render {
namespace {

namespace fs = std::filesystem;
using testing::ScratchDir;
using testing_support::Tree;
using testing_support::TreeChanges;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

Result Vtolsim(const fs::path& dir, const std::string& args) {
  const std::string command =
      "cd '" + dir.string() + "' && " + VTOLSIM_EXE + " " + args + " 2>&1 </dev/null";
  Result r;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[512];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  if (pipe) {
    const int status = ::pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  return r;
}

const std::string kSmall = " --width 64 --height 36 -q --start-x -1000 --end-x -990";

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const FlightLog a = MakeSyntheticApproach(-600.0, 0.1);
    FlightLog b = a;  // the second run 30 m ahead and 6 m higher all the way
    for (double& x : b.x_m) x += 30.0;
    for (double& h : b.h_m) h += 6.0;
    FlightLog late = a;
    for (double& t : late.t_s) t += 3.0;
    for (const char* d : {"rigid", "point-mass", "late"}) fs::create_directories(dir_ / d);
    WriteFlightLogCsv(a, dir_ / "rigid/log.csv");
    WriteFlightLogCsv(b, dir_ / "point-mass/log.csv");
    WriteFlightLogCsv(late, dir_ / "late/log.csv");
  }
  ScratchDir dir_;
};

TEST_F(CompareCli, WritesFramesOfBothRuns) {
  const Result r = Vtolsim(dir_.path(), "render rigid point-mass --compare --frames f" + kSmall);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(Vtolsim(dir_.path(), "render rigid --frames alone" + kSmall).exit_code, 0);
  const auto tree = Tree(dir_.path());
  ASSERT_EQ(tree.count("f/frame_000000.png"), 1u);
  // As many frames as the first run alone gives, and each one different: the ghost is in it.
  size_t frames = 0;
  for (const auto& [name, content] : tree) {
    if (name.rfind("alone/frame_", 0) != 0) continue;
    ++frames;
    const std::string twin = "f/" + name.substr(6);
    ASSERT_EQ(tree.count(twin), 1u) << twin;
    EXPECT_NE(tree.at(twin), content) << twin;
  }
  EXPECT_GT(frames, 0u);
  EXPECT_EQ(tree.count("f/frame_" + std::string(6 - std::to_string(frames).size(), '0') +
                       std::to_string(frames) + ".png"),
            0u);
}

TEST_F(CompareCli, RefusesRunsItCannotShowTogether) {
  const auto before = Tree(dir_.path());
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"render rigid late --compare --frames f", "clock"},
      {"render rigid missing --compare --frames f", "missing"},
      {"render rigid --compare --frames f", "--compare needs a second run"},
      {"render rigid point-mass --frames f", "only with --compare"},
  };
  for (const auto& c : cases) {
    const Result r = Vtolsim(dir_.path(), c.args + kSmall);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(TreeChanges(before, Tree(dir_.path())), "") << c.args;
  }
  // The clock message names both logs.
  const Result late = Vtolsim(dir_.path(), "render rigid late --compare --frames f" + kSmall);
  EXPECT_NE(late.output.find("late"), std::string::npos) << late.output;
  EXPECT_NE(late.output.find("rigid"), std::string::npos) << late.output;
}

}  // namespace
}  // namespace vtol::render
