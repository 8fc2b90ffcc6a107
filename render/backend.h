// Draws a Scene through a Camera into an Image. The OSMesa backend renders offscreen with
// OpenGL 3.3 core and multisampling; a build without OSMesa gets a backend that reports that it
// cannot draw 3-D views (2-D plots and dashboards need no backend).
#pragma once

#include <memory>
#include <string>

#include "camera.h"
#include "image.h"
#include "scene.h"

namespace snookie::render {

struct ViewOptions {
  int width = 1280, height = 720;  // [px]
  int samples = 4;                 // multisampling; 1 = off
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual bool available() const = 0;
  virtual std::string name() const = 0;
  // Throws std::runtime_error when the backend cannot draw.
  virtual Image draw(const Scene& scene, const Camera& camera, const ViewOptions& options) = 0;
};

// The backend this build has: "osmesa" or "none".
std::unique_ptr<Backend> make_backend();

// Called once at the start of a program that renders, before the first draw: llvmpipe's
// multi-megabyte buffers would otherwise be mapped and unmapped by glibc at every frame (3.5×
// slower).
void tune_allocator_for_rendering();

}  // namespace snookie::render
