// One set of video options (cli/video_args.h): `run --video` takes every option of `render`
// that shapes the video, passes them on to the renderer, and refuses what they cannot make
// before it flies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "helpers.h"

namespace vtol::test {
namespace {

namespace fs = std::filesystem;

// The options `vtolsim COMMAND --help` lists ("--width", "--quiet", ...).
std::set<std::string> HelpOptions(const std::string& command) {
  const auto help = RunVtolsim(command + " --help");
  std::set<std::string> options;
  std::istringstream lines(help.output);
  const std::regex option(R"(^\s+(?:-\w,)?(--[a-z0-9-]+))");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, option)) options.insert(m[1]);
  }
  return options;
}

bool HasRenderer() {
  return HelpOptions("run").count("--video") > 0;
}

std::string Probe(const fs::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames,r_frame_rate -of csv=p=0 '" +
      video.string() + "' 2>&1";
  std::string text;
  FILE* pipe = ::popen(command.c_str(), "r");
  char buffer[256];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
  if (pipe) ::pclose(pipe);
  return text;
}

TEST(VideoOptions, RunTakesEveryOptionOfRender) {
  if (!HasRenderer()) GTEST_SKIP() << "built without the renderer";
  const std::set<std::string> render = HelpOptions("render");
  const std::set<std::string> run = HelpOptions("run");
  // What render alone has: PNG frames, a file run does not write, and --compare, which
  // films a second run beside the first (run flies one).
  const std::set<std::string> render_only = {"--frames", "--compare"};
  ASSERT_GE(render.size(), 18u) << "the help's format changed";
  for (const std::string& option : render) {
    if (render_only.count(option)) continue;
    EXPECT_TRUE(run.count(option)) << "run --video does not take render's " << option;
  }
  for (const char* option : {"--start-t", "--end-t", "--start-x", "--end-x", "--width", "--fps",
                             "--camera", "--crf", "--no-overlay"}) {
    EXPECT_TRUE(render.count(option)) << option;
  }
}

// Handed on to the renderer: the video is the segment, size and rate asked for.
TEST(VideoOptions, RunVideoIsRenderedWithThem) {
  if (!HasRenderer()) GTEST_SKIP() << "built without the renderer";
  TempDir tmp;
  const fs::path out = tmp.path() / "r";
  const auto r = RunVtolsim("run " + ScenePath("run10-nominal.toml") + " --no-plots --out " +
                            out.string() + " --video " + (out / "v.mp4").string() +
                            " --start-t 10 --end-t 10.5 --fps 10 --width 64 --height 36 --camera "
                            "side --threads 1 --crf 30 --preset ultrafast --no-overlay -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Probe(out / "v.mp4"), "h264,64,36,10/1,5\n");  // round(0.5 s * 10 frames/s)
  EXPECT_EQ(r.output.find("render: "), std::string::npos) << "-q: no progress\n" << r.output;
}

// Refused before the flight, with nothing written: a segment of both kinds, a size H.264
// cannot take, an option of the video without a video.
TEST(VideoOptions, RunRefusesBadVideoOptionsBeforeItFlies) {
  if (!HasRenderer()) GTEST_SKIP() << "built without the renderer";
  const std::pair<std::string, std::string> cases[] = {
      {"--video v.mp4 --start-x -1000 --end-t 30", "by range or by time, not both"},
      {"--video v.mp4 --start-t 30 --end-t 20", "--end-t 20 lies before --start-t 30"},
      {"--video v.mp4 --width 65", "even width and height"},
      {"--width 640", "--width requires --video"},
      {"--start-t 3", "--start-t requires --video"},
      {"--camera side", "--camera requires --video"},
  };
  for (const auto& [options, message] : cases) {
    TempDir tmp;
    const auto r = RunVtolsim("run " + ScenePath("run10-nominal.toml") + " --no-plots --out " +
                                  (tmp.path() / "r").string() + " " + options,
                              "cd " + tmp.path().string() + " && ");
    EXPECT_EQ(r.exit_code, 2) << options << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << options << "\n" << r.output;
    EXPECT_EQ(r.output.find("reached-stop"), std::string::npos) << "flew first:\n" << r.output;
    EXPECT_TRUE(fs::is_empty(tmp.path())) << options;
  }
}

}  // namespace
}  // namespace vtol::test
