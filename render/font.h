// TrueType text through stb_truetype: glyph coverage bitmaps, cached per size.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string_view>
#include <vector>

namespace snookie::render {

struct Glyph {
  int width = 0, height = 0;       // bitmap size [px]
  int x_offset = 0, y_offset = 0;  // bitmap's top-left relative to the pen on the baseline [px]
  double advance = 0;              // pen advance [px]
  std::vector<unsigned char> coverage;  // row-major, 0..255
};

class Font {
 public:
  // Throws std::runtime_error when the file is missing or not a TrueType font.
  explicit Font(const std::filesystem::path& ttf_file);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // DejaVu Sans (fonts-dejavu-core), or the file in $SNOOKIE_FONT.
  static const Font& standard();

  const Glyph& glyph(char32_t codepoint, int pixel_height) const;
  double kerning(char32_t left, char32_t right, int pixel_height) const;  // [px]
  double ascent(int pixel_height) const;                                  // above the baseline [px]
  double text_width(std::string_view utf8, int pixel_height) const;       // [px]

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  mutable std::mutex mutex_;
  mutable std::map<std::pair<char32_t, int>, Glyph> cache_;
};

// Decodes UTF-8 (invalid bytes become U+FFFD).
std::vector<char32_t> decode_utf8(std::string_view s);

}  // namespace snookie::render
