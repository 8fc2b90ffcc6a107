#include "image.h"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace snookie::render {

static_assert(sizeof(Rgba) == 4, "Image::bytes() hands out packed RGBA");

Image::Image(int width, int height, Rgba fill) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 1..16384");
  }
  pixels_.assign(static_cast<size_t>(width) * static_cast<size_t>(height), fill);
}

void Image::blit(const Image& src, int x, int y) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width_, x + src.width()), y1 = std::min(height_, y + src.height());
  for (int yy = y0; yy < y1; ++yy) {
    for (int xx = x0; xx < x1; ++xx) at(xx, yy) = src.at(xx - x, yy - y);
  }
}

void Image::flip_rows() {
  const size_t w = static_cast<size_t>(width_);
  for (int y = 0; y < height_ / 2; ++y) {
    std::swap_ranges(pixels_.begin() + static_cast<long>(static_cast<size_t>(y) * w),
                     pixels_.begin() + static_cast<long>(static_cast<size_t>(y + 1) * w),
                     pixels_.begin() + static_cast<long>(static_cast<size_t>(height_ - 1 - y) * w));
  }
}

void write_png(const Image& image, const std::filesystem::path& file) {
  if (image.empty())
    throw std::runtime_error("cannot write an empty image to '" + file.string() + "'");
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path tmp =
      file.parent_path() / ("." + file.filename().string() + ".tmp" + std::to_string(::getpid()));
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width());
  png.height = static_cast<png_uint_32>(image.height());
  png.format = PNG_FORMAT_RGBA;
  const int ok = png_image_write_to_file(&png, tmp.c_str(), 0, image.bytes(), 0, nullptr);
  const std::string message = png.message;
  png_image_free(&png);
  if (!ok) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write PNG '" + file.string() + "': " + message);
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace snookie::render
