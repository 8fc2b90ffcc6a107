// libFuzzer target: any bytes as a mesh file. The first byte picks the format assimp is told
// (obj, stl, ply, off, gltf, glb); the rest is the file. Loading must end in a mesh or an
// InputError; a loaded mesh then gets its tree built and a few queries, which must return
// finite distances.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "mesh/mesh_loader.h"
#include "mesh/mesh_query.h"
#include "world/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* kFormats[] = {"obj", "stl", "ply", "off", "gltf", "glb"};
  const std::string hint = kFormats[data[0] % 6];
  snookie::mesh::MeshLimits limits;
  limits.max_triangles = 200000;  // keeps one input's work bounded
  try {
    auto mesh = std::make_shared<const snookie::mesh::TriangleMesh>(snookie::mesh::load_mesh_from_memory(
        data + 1, size - 1, hint, "<fuzz>." + hint, {}, limits));
    const snookie::mesh::MeshQuery q(mesh);
    const snookie::math::Vec3 c = q.bounding_center();
    const double r = q.bounding_radius();
    for (const snookie::math::Vec3& p : {c, snookie::math::Vec3(c + snookie::math::Vec3(r, 0, 0)),
                                         snookie::math::Vec3(c - snookie::math::Vec3(0, 2 * r, r))}) {
      const snookie::mesh::NearestPoint n = q.nearest(p);
      if (!std::isfinite(n.distance) || n.triangle < 0) std::abort();
    }
  } catch (const snookie::world::InputError&) {
  }
  return 0;
}
