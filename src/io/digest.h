// SHA-256 of a text, in hex: summary.json names the resolved world it ran by this, so that
// `sha256sum world.resolved.yaml` ties a result to its input.
#pragma once

#include <string>
#include <string_view>

namespace snookie::io {

std::string sha256_hex(std::string_view text);

}  // namespace snookie::io
