#include "font.h"

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb_truetype.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

#ifndef SNOOKIE_FONT_FILE
#define SNOOKIE_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
#endif

namespace snookie::render {

struct Font::Impl {
  std::vector<unsigned char> data;
  stbtt_fontinfo info{};
  float scale(int pixel_height) const {
    return stbtt_ScaleForPixelHeight(&info, static_cast<float>(pixel_height));
  }
};

Font::Font(const std::filesystem::path& ttf_file) : impl_(std::make_unique<Impl>()) {
  std::ifstream in(ttf_file, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot read font '" + ttf_file.string() +
                             "' (install fonts-dejavu-core, or set SNOOKIE_FONT)");
  impl_->data.assign(std::istreambuf_iterator<char>(in), {});
  const int offset = stbtt_GetFontOffsetForIndex(impl_->data.data(), 0);
  if (impl_->data.size() < 12 || offset < 0 ||
      !stbtt_InitFont(&impl_->info, impl_->data.data(), offset)) {
    throw std::runtime_error("'" + ttf_file.string() + "' is not a TrueType font");
  }
}

Font::~Font() = default;

const Font& Font::standard() {
  static const Font font([] {
    const char* env = std::getenv("SNOOKIE_FONT");
    return std::filesystem::path(env && *env ? env : SNOOKIE_FONT_FILE);
  }());
  return font;
}

const Glyph& Font::glyph(char32_t codepoint, int pixel_height) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto key = std::make_pair(codepoint, pixel_height);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  Glyph g;
  const float s = impl_->scale(pixel_height);
  const int cp = static_cast<int>(codepoint);
  int advance = 0, lsb = 0;
  stbtt_GetCodepointHMetrics(&impl_->info, cp, &advance, &lsb);
  g.advance = advance * static_cast<double>(s);
  unsigned char* bitmap = stbtt_GetCodepointBitmap(&impl_->info, 0, s, cp, &g.width, &g.height,
                                                   &g.x_offset, &g.y_offset);
  if (bitmap) {
    g.coverage.assign(bitmap,
                      bitmap + static_cast<size_t>(g.width) * static_cast<size_t>(g.height));
    stbtt_FreeBitmap(bitmap, nullptr);
  } else {
    g.width = g.height = 0;
  }
  return cache_.emplace(key, std::move(g)).first->second;
}

double Font::kerning(char32_t left, char32_t right, int pixel_height) const {
  return impl_->scale(pixel_height) * stbtt_GetCodepointKernAdvance(&impl_->info,
                                                                    static_cast<int>(left),
                                                                    static_cast<int>(right));
}

double Font::ascent(int pixel_height) const {
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&impl_->info, &ascent, &descent, &gap);
  return ascent * static_cast<double>(impl_->scale(pixel_height));
}

double Font::text_width(std::string_view utf8, int pixel_height) const {
  const std::vector<char32_t> cps = decode_utf8(utf8);
  double w = 0;
  for (size_t i = 0; i < cps.size(); ++i) {
    w += glyph(cps[i], pixel_height).advance;
    if (i + 1 < cps.size()) w += kerning(cps[i], cps[i + 1], pixel_height);
  }
  return w;
}

std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int extra = c < 0x80         ? 0
                      : (c >> 5) == 6  ? 1
                      : (c >> 4) == 14 ? 2
                      : (c >> 3) == 30 ? 3
                                       : -1;
    char32_t cp = extra <= 0 ? c : c & (0x3F >> extra);
    bool ok = extra >= 0;
    for (int k = 1; ok && k <= extra; ++k) {
      const size_t j = i + static_cast<size_t>(k);
      ok = j < s.size() && (static_cast<unsigned char>(s[j]) >> 6) == 2;
      if (ok) cp = (cp << 6) | (static_cast<unsigned char>(s[j]) & 0x3F);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += static_cast<size_t>(extra) + 1;
  }
  return out;
}

}  // namespace snookie::render
