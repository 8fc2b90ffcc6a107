// What ffprobe reads from a video file's first video stream, for tests that check videos
// independently of the encoder that wrote them.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace snookie::testing_support {

// "width=W\nheight=H\nnb_read_frames=N\ncodec_name=...\npix_fmt=...\n" (in ffprobe's order);
// empty when ffprobe cannot run.
inline std::string probe_video(const std::filesystem::path& file) {
  std::string quoted = "'";
  for (char c : file.string()) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  const std::string cmd =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=width,height,nb_read_frames,pix_fmt,codec_name -of default=noprint_wrappers=1 " +
      quoted;
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
  if (!p) return out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  return out;
}

}  // namespace snookie::testing_support
