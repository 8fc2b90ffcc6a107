#include "video.h"

#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <stdexcept>

namespace snookie::render {

VideoEncoder::VideoEncoder(const std::filesystem::path& file, const VideoOptions& o)
    : file_(file), options_(o) {
  if (o.width <= 0 || o.height <= 0 || o.width % 2 || o.height % 2) {
    throw std::runtime_error(fmt::format(
        "video size {}x{}: width and height must be positive and even", o.width, o.height));
  }
  if (!(o.fps > 0 && o.fps <= 240))
    throw std::runtime_error(fmt::format("video fps {}: expected 0 < fps <= 240", o.fps));
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    throw std::runtime_error("ffmpeg not found on PATH (install the ffmpeg package) to write '" +
                             file.string() + "'");
  }
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  partial_ = file.parent_path() /
             ("." + file.stem().string() + ".partial" + std::to_string(::getpid()) + ".mp4");
  // A write to a dead ffmpeg must fail with an error, not kill the program.
  ::signal(SIGPIPE, SIG_IGN);
  const std::string cmd = fmt::format(
      "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s {}x{} -r {} -i - "
      "-c:v libx264 -preset {} -crf {} -pix_fmt yuv420p -movflags +faststart '{}'",
      o.width, o.height, o.fps, o.preset, o.crf, partial_.string());
  pipe_ = ::popen(cmd.c_str(), "w");
  if (!pipe_) throw std::runtime_error("cannot start ffmpeg");
}

VideoEncoder::~VideoEncoder() {
  if (pipe_) {
    ::pclose(pipe_);
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
  }
}

void VideoEncoder::add(const Image& frame) {
  if (!pipe_) throw std::runtime_error("video already finished");
  if (frame.width() != options_.width || frame.height() != options_.height) {
    throw std::runtime_error(fmt::format("frame {}x{} in a {}x{} video", frame.width(),
                                         frame.height(), options_.width, options_.height));
  }
  const size_t bytes = static_cast<size_t>(frame.width()) * static_cast<size_t>(frame.height()) * 4;
  if (std::fwrite(frame.bytes(), 1, bytes, pipe_) != bytes) {
    throw std::runtime_error("ffmpeg stopped accepting frames for '" + file_.string() + "'");
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (!pipe_) return;
  const int status = ::pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || frames_ == 0) {
    std::error_code ec;
    std::filesystem::remove(partial_, ec);
    throw std::runtime_error(fmt::format("ffmpeg failed writing '{}' (status {}, {} frames)",
                                         file_.string(), status, frames_));
  }
  std::filesystem::rename(partial_, file_);
}

Progress::Progress(std::string label, long total, bool enabled)
    : label_(std::move(label)), total_(std::max(1L, total)), enabled_(enabled) {}

void Progress::update(long done) {
  if (!enabled_) return;
  const int percent = static_cast<int>(100 * std::clamp(done, 0L, total_) / total_);
  if (percent == last_percent_) return;
  // A terminal gets a bar redrawn in place; a log file a line every 10%.
  const bool tty = ::isatty(2);
  if (!tty && percent / 10 == last_percent_ / 10) return;
  last_percent_ = percent;
  if (!tty) {
    fmt::print(stderr, "{}: {:3d}%  {}/{}\n", label_, percent, done, total_);
    return;
  }
  const int width = 30, filled = percent * width / 100;
  fmt::print(stderr, "\r{} [{}{}] {:3d}%  {}/{}", label_,
             std::string(static_cast<size_t>(filled), '#'),
             std::string(static_cast<size_t>(width - filled), '.'), percent, done, total_);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_) return;
  update(total_);
  if (::isatty(2)) fmt::print(stderr, "\n");
}

}  // namespace snookie::render
