// An RGBA8 image, row 0 at the top, and PNG output. No GL here: backends fill images, plots
// draw on them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace snookie::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

class Image {
 public:
  Image() = default;
  Image(int width, int height, Rgba fill = {255, 255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return pixels_.empty(); }
  Rgba& at(int x, int y) {
    return pixels_[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)];
  }
  const Rgba& at(int x, int y) const {
    return pixels_[static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)];
  }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  const std::uint8_t* bytes() const {
    return reinterpret_cast<const std::uint8_t*>(pixels_.data());
  }
  std::uint8_t* bytes() { return reinterpret_cast<std::uint8_t*>(pixels_.data()); }

  // Copies `src` with its top-left corner at (x, y), clipped to this image.
  void blit(const Image& src, int x, int y);
  void flip_rows();  // GL reads images bottom-up

 private:
  int width_ = 0, height_ = 0;
  std::vector<Rgba> pixels_;
};

// Writes `file` atomically (a temporary file renamed into place); throws std::runtime_error.
void write_png(const Image& image, const std::filesystem::path& file);

}  // namespace snookie::render
