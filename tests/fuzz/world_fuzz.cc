// libFuzzer target: any bytes as a world file. Loading must end in a Model or an Error;
// anything else (another exception, a crash, a sanitizer report) is a finding. Paths in the
// input resolve against worlds/, so vehicle and mesh files from the worlds' seeds are found;
// tools/fuzz.sh gives the malformed worlds' seeds absolute paths.
#include <cstddef>
#include <cstdint>
#include <string>

#include "snookie/error.h"
#include "world/world_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)snookie::world::load_world_string(text, "<fuzz>", SNOOKIE_WORLDS_DIR);
  } catch (const snookie::Error&) {
  }
  return 0;
}
