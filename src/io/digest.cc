#include "io/digest.h"

#include <nettle/sha2.h>

#include <array>
#include <cstdint>

namespace snookie::io {

std::string sha256_hex(std::string_view text) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, text.size(), reinterpret_cast<const std::uint8_t*>(text.data()));
  std::array<std::uint8_t, SHA256_DIGEST_SIZE> digest{};
  sha256_digest(&ctx, digest.size(), digest.data());
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (std::uint8_t b : digest) (hex += kHex[b >> 4]) += kHex[b & 15];
  return hex;
}

}  // namespace snookie::io
