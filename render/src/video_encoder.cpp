#include "trackcover/render/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "trackcover/render/offscreen_renderer.hpp"
#include "trackcover/sim/output_files.hpp"

extern char** environ;

namespace trackcover::render {

namespace {

constexpr std::size_t kKeptOutput = 16 * 1024;  // the end of ffmpeg's stderr is what matters

std::string Tail(const std::string& text) {
  std::string t = text.size() > 2000 ? "..." + text.substr(text.size() - 2000) : text;
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  return t;
}

std::string DescribeStatus(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

}  // namespace

std::filesystem::path FindExecutable(const std::string& name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string::npos) {
    return ::access(name.c_str(), X_OK) == 0 ? std::filesystem::path(name)
                                             : std::filesystem::path();
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::filesystem::path candidate = std::filesystem::path(dir) / name;
    std::error_code ec;
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate, ec)) {
      return candidate;
    }
    start = end + 1;
  }
  return {};
}

void CheckFfmpegAvailable(const std::string& ffmpeg) {
  if (FindExecutable(ffmpeg).empty()) {
    throw MissingDependencyError("'" + ffmpeg +
                                 "' not found on PATH: --video needs ffmpeg; install the Debian "
                                 "package ffmpeg (tools/apt-packages.txt lists it)");
  }
}

VideoEncoder::VideoEncoder(const std::filesystem::path& path, const VideoOptions& options)
    : path_(path), options_(options) {
  if (options.width < 2 || options.height < 2 || options.width % 2 != 0 ||
      options.height % 2 != 0) {
    throw std::invalid_argument("video size " + std::to_string(options.width) + "x" +
                                std::to_string(options.height) +
                                " must be even in both directions (libx264, yuv420p)");
  }
  if (!(options.fps > 0)) throw std::invalid_argument("video fps must be > 0");
  const std::filesystem::path ffmpeg = FindExecutable(options.ffmpeg);
  if (ffmpeg.empty()) CheckFfmpegAvailable(options.ffmpeg);

  temp_path_ = sim::StagingPathFor(path);
  const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  std::vector<std::string> args = {ffmpeg.string(),
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgba",
                                   "-video_size",
                                   size,
                                   "-framerate",
                                   sim::FormatNumber(options.fps),
                                   "-i",
                                   "pipe:0",
                                   "-an",
                                   "-c:v",
                                   options.codec,
                                   "-preset",
                                   options.preset,
                                   "-crf",
                                   std::to_string(options.crf),
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-movflags",
                                   "+faststart",
                                   "-f",
                                   "mp4",
                                   temp_path_.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // A socket rather than a pipe for ffmpeg's stdin: send(MSG_NOSIGNAL) turns a dead reader
  // into EPIPE instead of a process-wide SIGPIPE.
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    throw std::runtime_error(std::string("socketpair: ") + std::strerror(errno));
  }
  int err[2];
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(sv[0]);
    ::close(sv[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, sv[1], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  const int rc = ::posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(sv[1]);
  ::close(err[1]);
  if (rc != 0) {
    ::close(sv[0]);
    ::close(err[0]);
    pid_ = -1;
    throw MissingDependencyError("cannot start " + ffmpeg.string() + ": " + std::strerror(rc) +
                                 " (Debian package ffmpeg)");
  }
  input_fd_ = sv[0];
  stderr_fd_ = err[0];
  reader_ = std::thread([this] {
    char buffer[4096];
    for (;;) {
      const ssize_t n = ::read(stderr_fd_, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      ffmpeg_output_.append(buffer, static_cast<std::size_t>(n));
      if (ffmpeg_output_.size() > 2 * kKeptOutput) {
        ffmpeg_output_.erase(0, ffmpeg_output_.size() - kKeptOutput);
      }
    }
  });
}

VideoEncoder::~VideoEncoder() {
  if (!finished_) Abort();
}

void VideoEncoder::Abort() {
  if (input_fd_ >= 0) ::close(input_fd_);
  input_fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (reader_.joinable()) reader_.join();
  if (stderr_fd_ >= 0) ::close(stderr_fd_);
  stderr_fd_ = -1;
  std::error_code ec;
  std::filesystem::remove(temp_path_, ec);
  finished_ = true;
}

void VideoEncoder::FailWithFfmpegOutput(const std::string& what) {
  if (input_fd_ >= 0) ::close(input_fd_);
  input_fd_ = -1;
  int status = 0;
  if (pid_ > 0) {
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }
  if (reader_.joinable()) reader_.join();
  const std::string output = Tail(ffmpeg_output_);
  Abort();
  sim::CheckInterrupted();  // ffmpeg had the same Ctrl-C: not a failure of its own
  throw VideoError("ffmpeg failed (" + DescribeStatus(status) + ") " + what +
                   (output.empty() ? "" : ":\n" + output));
}

void VideoEncoder::AddFrame(const Image& frame) {
  if (finished_ || input_fd_ < 0) throw std::logic_error("VideoEncoder: AddFrame after Finish");
  if (frame.width != options_.width || frame.height != options_.height) {
    throw std::invalid_argument("frame size differs from the video's");
  }
  const std::uint8_t* data = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = ::send(input_fd_, data, left, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      FailWithFfmpegOutput("while receiving frame " + std::to_string(frames_ + 1));
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoEncoder::Finish() {
  if (finished_) throw std::logic_error("VideoEncoder: Finish twice");
  ::close(input_fd_);
  input_fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (reader_.joinable()) reader_.join();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string output = Tail(ffmpeg_output_);
    Abort();
    sim::CheckInterrupted();
    throw VideoError("ffmpeg failed (" + DescribeStatus(status) + ") writing " + path_.string() +
                     (output.empty() ? "" : ":\n" + output));
  }
  ::close(stderr_fd_);
  stderr_fd_ = -1;
  std::error_code ec;
  std::filesystem::rename(temp_path_, path_, ec);
  if (ec) {
    Abort();  // removes the temporary
    throw VideoError("cannot rename the finished video to " + path_.string() + ": " + ec.message());
  }
  finished_ = true;
}

}  // namespace trackcover::render
