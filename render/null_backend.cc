// The backend of a build without OSMesa: the simulator and the 2-D plots work, 3-D views do not.
#include <malloc.h>

#include <stdexcept>

#include "backend.h"

namespace snookie::render {
namespace {

class NullBackend final : public Backend {
 public:
  bool available() const override { return false; }
  std::string name() const override { return "none"; }
  Image draw(const Scene&, const Camera&, const ViewOptions&) override {
    throw std::runtime_error(
        "this snookie was built without OSMesa: 3-D views are unavailable (install "
        "libosmesa6-dev and configure with SNOOKIE_OSMESA=ON)");
  }
};

}  // namespace

std::unique_ptr<Backend> make_backend() { return std::make_unique<NullBackend>(); }

void tune_allocator_for_rendering() {}

}  // namespace snookie::render
