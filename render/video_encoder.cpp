#include "render/video_encoder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "base/output_errors.h"
#include "base/temporaries.h"
#include "render/background_priority.h"
#include "render/error.h"
#include "render/ycbcr.h"

extern char** environ;  // POSIX: the process environment, passed on to ffmpeg

namespace vtol::render {

VideoEncoder::VideoEncoder(const EncoderOptions& options, const std::filesystem::path& output)
    : options_(options) {
  if (options.width_px % 2 != 0 || options.height_px % 2 != 0) {
    throw Error(fmt::format("H.264 video needs an even width and height, got {}x{}",
                            options.width_px, options.height_px));
  }
  // ffmpeg's stderr goes to a file read only on failure, never able to block ffmpeg the way
  // an unread pipe could. It is unlinked at once (no name left behind, even after a
  // SIGKILL) and lives beside the output, never in the system's temporary directory.
  output_dir_ = output.has_parent_path() ? output.parent_path() : std::filesystem::path(".");
  std::string log_template = (output_dir_ / ".ffmpeg-XXXXXX").string();
  log_fd_ = ::mkostemp(log_template.data(), O_CLOEXEC);
  if (log_fd_ < 0) {
    throw base::OutputFailed("cannot create a file for ffmpeg's messages in '" +
                             output_dir_.string() + "': " + std::strerror(errno));
  }
  ::unlink(log_template.c_str());

  int sockets[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
    ::close(log_fd_);
    throw Error(std::string("cannot create the pipe to ffmpeg: ") + std::strerror(errno));
  }
  // In: raw YCbCr 4:2:0 frames, BT.709 limited range (converted by us, ycbcr.h). Out: H.264
  // tagged as such, with the sRGB transfer the frames were encoded with: the matrix HD
  // players assume (ffmpeg's own default, BT.601 untagged, shifts reds and greens).
  // clang-format off
  const std::vector<std::string> args = {
      options.ffmpeg.string(), "-hide_banner", "-loglevel", "error",
      "-f", "rawvideo", "-pix_fmt", "yuv420p",
      "-video_size", fmt::format("{}x{}", options.width_px, options.height_px),
      "-framerate", fmt::format("{}", options.fps), "-i", "pipe:0", "-an",
      "-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc", "iec61966-2-1",
      "-color_range", "tv", "-chroma_sample_location", "center",  // 2x2 block means
      "-c:v", "libx264", "-preset", options.preset, "-crf", std::to_string(options.crf),
      "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", "-y", output.string()};
  // clang-format on
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sockets[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, log_fd_, STDERR_FILENO);
  posix_spawnattr_t attributes;
  base::InitChildSpawnAttributes(&attributes);
  const int spawn_error =
      ::posix_spawn(&pid_, options.ffmpeg.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  ::close(sockets[1]);
  if (spawn_error != 0) {
    ::close(sockets[0]);
    ::close(log_fd_);
    pid_ = -1;
    throw Error("cannot start ffmpeg ('" + options.ffmpeg.string() +
                "'): " + std::strerror(spawn_error));
  }
  socket_fd_ = sockets[0];
  base::RegisterChild(pid_);
  // Behind the renderers. ffmpeg is just past exec here and starts x264's threads later,
  // from its main thread: they inherit the lower priority.
  RunInBackground(pid_);
}

VideoEncoder::~VideoEncoder() {
  if (socket_fd_ >= 0) ::close(socket_fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    Reap();
  }
  if (log_fd_ >= 0) ::close(log_fd_);
}

int VideoEncoder::Reap() {
  const int status = base::ReapChild(pid_);
  pid_ = -1;
  return status;
}

std::string VideoEncoder::FfmpegMessage() const {
  std::string text;
  char buffer[4096];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(log_fd_, buffer, sizeof buffer, at);
    if (n <= 0) break;
    text.append(buffer, static_cast<size_t>(n));
    at += n;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (text.size() > 2000) text = "..." + text.substr(text.size() - 2000);
  if (!text.empty()) return text;
  // On a full disk ffmpeg cannot write its message either (the log is beside the output).
  struct statvfs fs {};
  if (::fstatvfs(log_fd_, &fs) == 0 && fs.f_bavail * fs.f_frsize < (1u << 20)) {
    return fmt::format("(no message; the file system of '{}' has {} KiB free)",
                       output_dir_.string(), fs.f_bavail * fs.f_frsize / 1024);
  }
  return "(no message)";
}

void VideoEncoder::Write(const Image& frame, int64_t index) {
  if (frame.width_px != options_.width_px || frame.height_px != options_.height_px) {
    throw Error(fmt::format("frame {} is {}x{}, the video {}x{}", index, frame.width_px,
                            frame.height_px, options_.width_px, options_.height_px));
  }
  ToYcbcr420Bt709(frame, &ycbcr_);
  const uint8_t* data = ycbcr_.data();
  size_t left = ycbcr_.size();
  while (left > 0) {
    const ssize_t sent = ::send(socket_fd_, data, left, MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EINTR) continue;
      throw base::OutputFailed(
          fmt::format("ffmpeg stopped reading at frame {}: {}", index, FfmpegMessage()));
    }
    data += sent;
    left -= static_cast<size_t>(sent);
  }
}

void VideoEncoder::Finish() {
  if (pid_ <= 0) return;
  ::close(socket_fd_);  // end of stream: ffmpeg flushes and writes the MP4 index
  socket_fd_ = -1;
  const int status = Reap();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw base::OutputFailed("ffmpeg failed: " + FfmpegMessage());
  }
}

}  // namespace vtol::render
