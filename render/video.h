// MP4 video through the ffmpeg command-line tool (libx264, yuv420p): raw RGBA frames go down a
// pipe. The file appears only when the encoder finished cleanly.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include "image.h"

namespace snookie::render {

struct VideoOptions {
  int width = 1280, height = 720;  // even, for yuv420p [px]
  double fps = 30;
  std::string preset = "veryfast";  // x264 speed/size trade-off
  int crf = 23;                     // x264 quality (lower is better)
};

class VideoEncoder {
 public:
  // Starts ffmpeg; throws std::runtime_error when it is missing or the size is not even.
  VideoEncoder(const std::filesystem::path& file, const VideoOptions& options);
  ~VideoEncoder();  // without finish(): stops ffmpeg and removes the partial file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add(const Image& frame);  // must have the video's size
  // Waits for ffmpeg and moves the video into place; throws if ffmpeg failed.
  void finish();
  long frames() const { return frames_; }

 private:
  std::filesystem::path file_, partial_;
  VideoOptions options_;
  std::FILE* pipe_ = nullptr;
  long frames_ = 0;
};

// A progress bar on stderr: "label [#####.....]  45%  810/1800".
class Progress {
 public:
  Progress(std::string label, long total, bool enabled = true);
  void update(long done);
  void finish();

 private:
  std::string label_;
  long total_;
  bool enabled_;
  int last_percent_ = -1;
};

}  // namespace snookie::render
