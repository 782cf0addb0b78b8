// Videos end to end: a short MP4 checked with ffprobe, PNG frames, and the failures that
// must give a clear error and leave no partial output (no ffmpeg, ffmpeg dying, a missing
// asset, a corrupt log, bad options), through the C++ API and the vtolsim command.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "render/synthetic_log.h"
#include "render/video.h"
#include "test_util.h"

namespace vtol::render {
namespace {

using testing::ScratchDir;

std::string RunShell(const std::string& command, int* exit_code) {
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  std::array<char, 512> buffer{};
  while (pipe != nullptr && std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) {
    output += buffer.data();
  }
  const int status = pipe != nullptr ? ::pclose(pipe) : -1;
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

VideoOptions SmallVideo(const std::filesystem::path& out) {
  VideoOptions options;
  options.video_path = out;
  options.width_px = 192;
  options.height_px = 108;
  options.start_x_m = -2000.0;
  options.end_x_m = -1925.0;  // 3 s at 25 m/s
  options.progress = false;
  options.preset = "ultrafast";
  return options;
}

std::string ErrorOf(const FlightLog& log, const VideoOptions& options) {
  try {
    RenderVideo(log, options);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Video, ThreeSecondsMakeAValidMp4OfNinetyFrames) {
  ScratchDir dir;
  WriteFlightLogCsv(MakeSyntheticApproach(-600.0, 0.1), dir / "log.csv");
  const RenderStats stats = RenderVideo(dir.path(), SmallVideo(dir / "approach.mp4"));
  EXPECT_EQ(stats.frames, 90);
  int code = 0;
  const std::string probe = RunShell(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames,r_frame_rate -of csv=p=0 " +
          (dir / "approach.mp4").string(),
      &code);
  EXPECT_EQ(code, 0);
  EXPECT_EQ(probe, "h264,192,108,30/1,90\n");
  EXPECT_EQ(dir.EntryCount(), 2u);  // log.csv and approach.mp4: no temporaries left
}

TEST(Video, FramesDirectoryGetsNumberedPngs) {
  ScratchDir dir;
  VideoOptions options = SmallVideo("");
  options.frames_dir = dir / "frames";
  options.end_x_m = -1996.0;  // 0.16 s: 5 frames
  RenderVideo(MakeSyntheticApproach(-600.0, 0.1), options);
  for (int i = 0; i < 5; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", i);
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "frames" / name)) << name;
  }
  EXPECT_EQ(dir.EntryCount(), 1u);
}

TEST(Video, FramesDoNotDependOnTheNumberOfRenderThreads) {
  ScratchDir dir;
  const FlightLog log = MakeSyntheticApproach(-600.0, 0.1);
  VideoOptions options = SmallVideo("");
  options.end_x_m = -1996.0;  // 5 frames
  for (const int threads : {1, 3}) {
    options.frames_dir = dir / ("threads" + std::to_string(threads));
    options.render_threads = threads;
    RenderVideo(log, options);
  }
  for (int i = 0; i < 5; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", i);
    std::ifstream a(dir / "threads1" / name, std::ios::binary),
        b(dir / "threads3" / name, std::ios::binary);
    const std::string bytes_a((std::istreambuf_iterator<char>(a)),
                              std::istreambuf_iterator<char>());
    const std::string bytes_b((std::istreambuf_iterator<char>(b)),
                              std::istreambuf_iterator<char>());
    EXPECT_FALSE(bytes_a.empty()) << name;
    EXPECT_TRUE(bytes_a == bytes_b) << name;
  }
}

TEST(Video, AbsentFfmpegFailsBeforeRendering) {
  ScratchDir dir;
  VideoOptions options = SmallVideo(dir / "out.mp4");
  options.ffmpeg = (dir / "no-such-ffmpeg").string();
  const std::string error = ErrorOf(MakeSyntheticApproach(-600.0, 0.1), options);
  EXPECT_NE(error.find("ffmpeg not found"), std::string::npos) << error;
  EXPECT_EQ(dir.EntryCount(), 0u);
}

TEST(Video, FfmpegFailingMidwayLeavesNothing) {
  ScratchDir dir;
  testing::WriteText(dir / "bad-ffmpeg",
                     "#!/bin/sh\necho 'simulated encoder failure' >&2\nexit 3\n");
  std::filesystem::permissions(dir / "bad-ffmpeg", std::filesystem::perms::owner_all);
  VideoOptions options = SmallVideo(dir / "out.mp4");
  options.ffmpeg = (dir / "bad-ffmpeg").string();
  const std::string error = ErrorOf(MakeSyntheticApproach(-600.0, 0.1), options);
  EXPECT_NE(error.find("simulated encoder failure"), std::string::npos) << error;
  EXPECT_EQ(dir.EntryCount(), 1u);  // only the fake ffmpeg
}

TEST(Video, MissingAssetLeavesNothing) {
  ScratchDir dir;
  std::filesystem::create_directory(dir / "assets");
  VideoOptions options = SmallVideo(dir / "out.mp4");
  options.asset_dir = dir / "assets";
  const std::string error = ErrorOf(MakeSyntheticApproach(-600.0, 0.1), options);
  EXPECT_NE(error.find("helicopter.glb"), std::string::npos) << error;
  EXPECT_EQ(dir.EntryCount(), 1u);
}

// The command line: exit code 2 with a message on stderr, and no output file.
class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override { WriteFlightLogCsv(MakeSyntheticApproach(-600.0, 0.1), dir_ / "log.csv"); }
  std::string Render(const std::string& args, int* code, const std::string& env = "") {
    return RunShell(env + " " + VTOLSIM_EXE + " render " + args + " --width 96 --height 54 -q 2>&1",
                    code);
  }
  ScratchDir dir_;
};

TEST_F(RenderCommand, WritesAVideo) {
  int code = -1;
  const std::string out = Render((dir_ / "log.csv").string() + " --video " +
                                     (dir_ / "a.mp4").string() + " --start-x -1000 --end-x -990",
                                 &code);
  EXPECT_EQ(code, 0) << out;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "a.mp4"));
}

TEST_F(RenderCommand, NoFfmpegOnPathExitsTwo) {
  int code = -1;
  const std::string out = Render(dir_.path().string() + " --video " + (dir_ / "a.mp4").string(),
                                 &code, "env PATH=/nonexistent");
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("ffmpeg not found"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "a.mp4"));
  EXPECT_EQ(dir_.EntryCount(), 1u);
}

TEST_F(RenderCommand, CorruptLogExitsTwoNamingTheLine) {
  testing::WriteText(dir_ / "bad.csv", "t_s,x_m,h_m,theta_deg\n0,-10,5,1\n0.1,-9,5\n");
  int code = -1;
  const std::string out =
      Render((dir_ / "bad.csv").string() + " --video " + (dir_ / "a.mp4").string(), &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("bad.csv:3"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "a.mp4"));
}

TEST_F(RenderCommand, BadOptionsExitTwo) {
  int code = -1;
  std::string out = Render(dir_.path().string() + " --video x.mp4 --camera drone", &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("unknown camera"), std::string::npos) << out;
  out = Render((dir_ / "missing").string() + " --video " + (dir_ / "a.mp4").string(), &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("no such file"), std::string::npos) << out;
  out = Render(dir_.path().string(), &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("--video"), std::string::npos) << out;
  out = Render(dir_.path().string() + " --video " + (dir_ / "a.mp4").string() + " --start-x 100",
               &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("never reaches"), std::string::npos) << out;
  EXPECT_EQ(dir_.EntryCount(), 1u);
}

}  // namespace
}  // namespace vtol::render
