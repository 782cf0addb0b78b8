// `vtolsim render` and its outputs (docs/OUTPUTS.md): a video or a frames directory that
// vtolsim did not write is refused, its own are replaced, and a signal or a full disk
// mid-render leaves the previous outputs and no temporaries.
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

int Vtolsim(const fs::path& dir, const std::string& args) {
  const std::string command =
      "cd '" + dir.string() + "' && " + VTOLSIM_EXE + " " + args + " >/dev/null 2>&1 </dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Its output (stdout and stderr), run in `dir`.
std::string Output(const fs::path& dir, const std::string& args) {
  const std::string command =
      "cd '" + dir.string() + "' && " + VTOLSIM_EXE + " " + args + " 2>&1 </dev/null";
  std::string text;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[512];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
  if (pipe) ::pclose(pipe);
  return text;
}

const std::string kSmall = " --width 64 --height 36 -q --start-x -1000 --end-x -990";

class RenderOutputs : public ::testing::Test {
 protected:
  void SetUp() override { WriteFlightLogCsv(MakeSyntheticApproach(-600.0, 0.1), dir_ / "log.csv"); }
  ScratchDir dir_;
};

TEST_F(RenderOutputs, ForeignOutputsAreRefusedAndItsOwnReplaced) {
  testing::WriteText(dir_ / "theirs.mp4", "not ours");
  fs::create_directories(dir_ / "frames-theirs");
  testing::WriteText(dir_ / "frames-theirs/frame_000000.png", "theirs");
  const auto before = Tree(dir_.path());
  for (const char* args : {"--video theirs.mp4", "--video .", "--frames frames-theirs",
                           "--frames .", "--frames log.csv", "--frames /"}) {
    EXPECT_EQ(Vtolsim(dir_.path(), "render log.csv " + std::string(args) + kSmall), 2) << args;
  }
  EXPECT_EQ(TreeChanges(before, Tree(dir_.path())), "");
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(Vtolsim(dir_.path(), "render log.csv --video v.mp4 --frames f" + kSmall), 0);
  }
  EXPECT_TRUE(fs::is_regular_file(dir_ / "v.mp4"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "f/frame_000000.png"));
  // A frame changed by hand is refused before anything is drawn: before the renderer even
  // looks for its assets.
  testing::WriteText(dir_ / "f/frame_000003.png", "edited");
  const std::string refused =
      Output(dir_.path(), "render log.csv --frames f --assets /nonexistent" + kSmall);
  EXPECT_NE(refused.find("frame_000003.png"), std::string::npos) << refused;
  EXPECT_EQ(refused.find("helicopter"), std::string::npos) << refused;
  ASSERT_EQ(Vtolsim(dir_.path(), "render log.csv --frames f --force" + kSmall), 0);
  EXPECT_TRUE(testing_support::Temporaries(dir_.path()).empty());
  // --force writes frames into a foreign directory and deletes nothing there.
  testing::WriteText(dir_ / "frames-theirs/notes.txt", "keep");
  ASSERT_EQ(Vtolsim(dir_.path(), "render log.csv --frames frames-theirs --force" + kSmall), 0);
  EXPECT_EQ(Tree(dir_ / "frames-theirs").at("notes.txt"), "keep");
}

TEST_F(RenderOutputs, SignalsMidRenderLeaveThePreviousOutputsAndNoTemporaries) {
  ASSERT_EQ(Vtolsim(dir_.path(), "render log.csv --video v.mp4 --frames f" + kSmall), 0);
  const auto before = Tree(dir_.path());
  for (int sig : {SIGINT, SIGTERM, SIGKILL}) {
    // The whole synthetic approach at 60 frames/s: seconds of work.
    const pid_t pid =
        testing_support::Start(VTOLSIM_EXE,
                               {"render", "log.csv", "--video", "v.mp4", "--frames", "f", "--width",
                                "64", "--height", "36", "--fps", "60", "-q"},
                               dir_.path());
    ASSERT_GT(pid, 0);
    const fs::path frames = dir_ / (".f.vtolsim-tmp-" + std::to_string(pid));
    ASSERT_TRUE(
        testing_support::WaitFor([&] { return fs::exists(frames / "frame_000010.png"); }, 20))
        << "signal " << sig;
    ::kill(pid, sig);
    const int status = testing_support::Wait(pid);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), sig);
    if (sig != SIGKILL) {
      EXPECT_EQ(TreeChanges(before, Tree(dir_.path())), "") << "signal " << sig;
    } else {
      EXPECT_FALSE(testing_support::Temporaries(dir_.path()).empty());
      EXPECT_TRUE(Tree(dir_.path()).at("v.mp4") == before.at("v.mp4"));
      ASSERT_EQ(Vtolsim(dir_.path(), "render log.csv --video v.mp4 --frames f" + kSmall), 0);
    }
    EXPECT_TRUE(testing_support::Temporaries(dir_.path()).empty()) << "signal " << sig;
  }
}

TEST_F(RenderOutputs, SigtermWhileWritingFramesLeavesNoTemporaries) {
  // Frames only: no ffmpeg to stop first, the writer thread is busy putting PNGs into the
  // temporary the cleanup removes. Repeated, since the race it guards is one of timing.
  for (int attempt = 0; attempt < 8; ++attempt) {
    const pid_t pid = testing_support::Start(VTOLSIM_EXE,
                                             {"render", "log.csv", "--frames", "f", "--width", "64",
                                              "--height", "36", "--fps", "60", "-q"},
                                             dir_.path());
    ASSERT_GT(pid, 0);
    const fs::path frames = dir_ / (".f.vtolsim-tmp-" + std::to_string(pid));
    ASSERT_TRUE(testing_support::WaitFor(
        [&] { return fs::exists(frames / ("frame_00001" + std::to_string(attempt) + ".png")); },
        20));
    ::kill(pid, SIGTERM);
    const int status = testing_support::Wait(pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << attempt;
    EXPECT_TRUE(testing_support::Temporaries(dir_.path()).empty()) << attempt;
    EXPECT_FALSE(fs::exists(dir_ / "f")) << attempt;
  }
}

TEST_F(RenderOutputs, AFullDiskIsExitOneAndLeavesNothingPartial) {
  testing_support::ScopedTmpfs small(dir_ / "small", "300k");
  if (!small.mounted()) GTEST_SKIP() << small.why();
  const fs::path root = dir_ / "small";
  ASSERT_EQ(Vtolsim(root, "render ../log.csv --frames f" + kSmall), 0);
  const auto before = Tree(root);
  for (const char* args :
       {"--frames f --width 640 --height 360", "--frames g --width 640 --height 360",
        "--video v.mp4 --width 1280 --height 720 --crf 0"}) {
    EXPECT_EQ(Vtolsim(root, "render ../log.csv -q --fps 60 " + std::string(args)), 1) << args;
    EXPECT_EQ(TreeChanges(before, Tree(root)), "") << args;
  }
}

// The frames in `dir` (beside them the directory's manifest, docs/OUTPUTS.md).
size_t FrameCount(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    n += e.path().extension() == ".png" && e.path().filename().string().rfind("frame_", 0) == 0;
  }
  return n;
}

// --start-t/--end-t film seconds of flight: round((end - start) * fps) frames, as the log's
// t_s counts them. The render says it is done once (it said so twice: the progress's last
// line and the command's).
TEST_F(RenderOutputs, ATimeSegmentHasItsFramesAndTheRenderSaysItIsDoneOnce) {
  const std::string small = " --width 64 --height 36 --fps 10";
  const std::string done =
      Output(dir_.path(), "render log.csv --frames f --start-t 2 --end-t 3.5" + small);
  ASSERT_TRUE(fs::is_directory(dir_ / "f")) << done;
  EXPECT_EQ(FrameCount(dir_ / "f"), 15u) << done;  // round(1.5 s * 10 frames/s)
  size_t lines = 0;
  for (size_t at = done.find("frames in"); at != std::string::npos;
       at = done.find("frames in", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, 1u) << done;
  EXPECT_NE(done.find("vtolsim render: 15 frames in "), std::string::npos) << done;
  // 23.45 s to 23.9 s at 20 frames/s: 9 frames.
  ASSERT_EQ(Vtolsim(dir_.path(),
                    "render log.csv --frames g -q --start-t 23.45 --end-t 23.9 "
                    "--width 64 --height 36 --fps 20"),
            0);
  EXPECT_EQ(FrameCount(dir_ / "g"), 9u);
}

TEST_F(RenderOutputs, ASegmentByRangeAndByTimeAtOnceIsRefused) {
  const auto before = Tree(dir_.path());
  for (const char* segment : {"--start-x -1000 --end-t 30", "--start-t 2 --end-x -900",
                              "--start-x -1000 --end-x -990 --start-t 2"}) {
    const std::string args =
        "render log.csv --frames f --video v.mp4 -q --width 64 --height 36 " + std::string(segment);
    EXPECT_EQ(Vtolsim(dir_.path(), args), 2) << args;
    const std::string said = Output(dir_.path(), args);
    EXPECT_NE(said.find("give the segment by range or by time, not both"), std::string::npos)
        << said;
  }
  // Times the flight does not have: refused before any frame, naming what the log covers.
  const std::string outside =
      Output(dir_.path(), "render log.csv --frames f -q --width 64 --height 36 --start-t 500");
  EXPECT_NE(outside.find("lies outside the flight"), std::string::npos) << outside;
  EXPECT_EQ(TreeChanges(before, Tree(dir_.path())), "");
}

}  // namespace
}  // namespace vtol::render

namespace vtol::render {
namespace {

// The renderer is a program of its own: vtolsim links none of it, and `run --video`
// reaches it through vtolsim-render on the staged run.
TEST(RendererProcess, VtolsimLinksNoPartOfTheRenderer) {
  FILE* pipe = ::popen((std::string("ldd ") + VTOLSIM_EXE + " 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string libraries;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) libraries += buffer;
  ::pclose(pipe);
  ASSERT_NE(libraries.find("libode"), std::string::npos) << libraries;  // ldd worked
  for (const char* renderer : {"OSMesa", "LLVM", "assimp"}) {
    EXPECT_EQ(libraries.find(renderer), std::string::npos) << renderer << "\n" << libraries;
  }
}

TEST(RendererProcess, RunWithVideoWritesTheRunAndItsVideoTogether) {
  ScratchDir dir;
  testing::WriteText(dir / "short.toml", "name = \"short\"\n[sim]\nstop_x_m = -3400\n");
  ASSERT_EQ(Vtolsim(dir.path(), "run short.toml --no-plots --out out --video out/v.mp4"), 0);
  const auto tree = Tree(dir.path());
  ASSERT_EQ(tree.count("out/v.mp4"), 1u);
  const std::string& mp4 = tree.at("out/v.mp4");
  ASSERT_GT(mp4.size(), 1000u);
  EXPECT_EQ(mp4.substr(4, 4), "ftyp");  // an MP4
  EXPECT_EQ(tree.count("out/log.csv"), 1u);
  EXPECT_NE(tree.at("out/.vtolsim-manifest.json").find("v.mp4"), std::string::npos);
  for (const auto& [name, content] : tree) {
    EXPECT_EQ(name.find("vtolsim-tmp"), std::string::npos) << "left behind: " << name;
  }
}

}  // namespace
}  // namespace vtol::render
