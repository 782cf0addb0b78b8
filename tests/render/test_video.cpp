// Videos end to end: a short MP4 checked with ffprobe, PNG frames, and the failures that
// must give a clear error and leave no partial output (no ffmpeg, ffmpeg dying, a missing
// asset, a corrupt log, bad options), through the C++ API and the vtolsim command.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "base/output_set.h"
#include "render/video.h"
#include "synthetic_log.h"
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
  options.segment.start_x_m = -2000.0;
  options.segment.end_x_m = -1925.0;  // 3 s at 25 m/s
  options.progress = false;
  options.preset = "ultrafast";
  return options;
}

// Renders as a caller must, through an output (base/output_set.h) that puts the video in
// place only when it is complete; returns the error's message.
std::string ErrorOf(const FlightLog& log, VideoOptions options) {
  try {
    base::FileOutput out(options.video_path);
    options.video_path = out.temp_path();
    RenderVideo(log, options);
    out.Commit();
  } catch (const std::exception& e) {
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

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The MP4 carries BT.709 YCbCr in limited range, tagged so: its luma is the BT.709 luma
// of the rendered sRGB frame (written as PNG beside it), Y = 16 + 219 (0.2126 R' + 0.7152
// G' + 0.0722 B'). ffmpeg's untagged default, BT.601, is off by a mean 1.4 levels on
// this frame's greens, and HD players would decode it with the wrong matrix.
TEST(Video, IsTaggedBt709AndItsLumaIsTheBt709LumaOfTheFrame) {
  ScratchDir dir;
  VideoOptions options = SmallVideo(dir / "clip.mp4");
  options.frames_dir = dir / "frames";
  options.segment.end_x_m = -1999.0;  // one frame
  options.crf = 8;                    // near-lossless, so that the difference is the matrix's
  RenderVideo(MakeSyntheticApproach(-600.0, 0.1), options);
  int code = 0;
  const std::string tags = RunShell(
      "ffprobe -v error -select_streams v:0 -show_entries "
      "stream=pix_fmt,color_range,color_space,color_primaries,color_transfer,chroma_location "
      "-of csv=p=0 " +
          (dir / "clip.mp4").string(),
      &code);
  EXPECT_EQ(tags, "yuv420p,tv,bt709,iec61966-2-1,bt709,center\n");
  const auto decode_first_frame = [&](const std::string& input, const std::string& pix_fmt,
                                      const std::string& output) {
    RunShell("ffmpeg -v error -i " + (dir / input).string() + " -frames:v 1 -f rawvideo -pix_fmt " +
                 pix_fmt + " " + (dir / output).string(),
             &code);
    return code;
  };
  ASSERT_EQ(decode_first_frame("frames/frame_000000.png", "rgb24", "frame.rgb"), 0);
  ASSERT_EQ(decode_first_frame("clip.mp4", "yuv420p", "frame.yuv"), 0);  // Y plane first
  const std::string rgb = ReadBytes(dir / "frame.rgb"), yuv = ReadBytes(dir / "frame.yuv");
  const size_t pixels = 192 * 108;
  ASSERT_EQ(rgb.size(), 3 * pixels);
  ASSERT_EQ(yuv.size(), pixels * 3 / 2);
  double sum = 0.0, sum_abs = 0.0;
  for (size_t i = 0; i < pixels; ++i) {
    const auto channel = [&](size_t c) { return static_cast<uint8_t>(rgb[3 * i + c]) / 255.0; };
    const double expected =
        16.0 + 219.0 * (0.2126 * channel(0) + 0.7152 * channel(1) + 0.0722 * channel(2));
    const double error = static_cast<uint8_t>(yuv[i]) - expected;
    sum += error;
    sum_abs += std::abs(error);
  }
  EXPECT_LT(std::abs(sum / pixels), 0.75);
  EXPECT_LT(sum_abs / pixels, 1.5);
}

TEST(Video, FramesDirectoryGetsNumberedPngs) {
  ScratchDir dir;
  VideoOptions options = SmallVideo("");
  options.frames_dir = dir / "frames";
  options.segment.end_x_m = -1996.0;  // 0.16 s: 5 frames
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
  options.segment.end_x_m = -1996.0;  // 5 frames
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
  EXPECT_NE(out.find("missing: cannot open the run log (No such file or directory)"),
            std::string::npos)
      << out;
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
