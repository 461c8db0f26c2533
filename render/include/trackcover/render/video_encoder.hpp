#pragma once
// H.264 MP4 through an ffmpeg child process fed raw RGBA frames on its standard input. The
// file appears under its name only when ffmpeg exits 0; otherwise nothing is left behind.
#include <sys/types.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

#include "trackcover/render/image.hpp"
#include "trackcover/sim/temporaries.hpp"

namespace trackcover::render {

// ffmpeg failed; the message carries its exit status and the end of what it printed.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VideoOptions {
  int width = 1280;  // even: libx264 with yuv420p needs it
  int height = 720;
  double fps = 30.0;
  std::string ffmpeg = "ffmpeg";  // looked up on PATH unless it holds a '/'
  std::string codec = "libx264";
  std::string preset = "veryfast";  // ~87 fps encoding at 1280x720 on this machine
  int crf = 20;
};

// The executable `name` resolves to (PATH search unless it holds a '/'), or empty.
std::filesystem::path FindExecutable(const std::string& name);

// Throws MissingDependencyError naming Debian's ffmpeg package when `ffmpeg` is not found.
void CheckFfmpegAvailable(const std::string& ffmpeg = "ffmpeg");

class VideoEncoder {
 public:
  // Starts ffmpeg writing to a temporary name beside `path` (.NAME.partial-PID,
  // sim::StagingPathFor). Throws MissingDependencyError without ffmpeg, std::invalid_argument
  // for odd sizes or fps <= 0. While the encoder lives, SIGINT/SIGTERM wait for its destructor
  // (sim::TemporaryScope); if one arrived, a failing ffmpeg (killed by the same Ctrl-C) throws
  // sim::Interrupted rather than VideoError.
  VideoEncoder(const std::filesystem::path& path, const VideoOptions& options);
  // Without a successful Finish: stops ffmpeg and deletes the temporary file.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void AddFrame(const Image& frame);  // throws VideoError if ffmpeg has gone
  // Closes the stream, waits for ffmpeg, checks its exit status and renames the file.
  void Finish();
  int frames() const { return frames_; }

 private:
  void Abort();
  [[noreturn]] void FailWithFfmpegOutput(const std::string& what);

  sim::TemporaryScope scope_;  // first: released after the temporary is gone
  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  VideoOptions options_;
  pid_t pid_ = -1;
  int input_fd_ = -1;  // our end of ffmpeg's stdin (a socket, so a dead reader is EPIPE)
  int stderr_fd_ = -1;
  std::string ffmpeg_output_;  // ffmpeg's stderr, collected by `reader_`
  std::thread reader_;
  int frames_ = 0;
  bool finished_ = false;
};

}  // namespace trackcover::render
