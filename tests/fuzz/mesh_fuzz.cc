// libFuzzer target: any bytes as a mesh file, loaded the way world files load meshes. The first
// byte picks the file's extension (obj, stl, ply, off, gltf, glb), the rest is the file, written
// to a scratch file and read by mesh::load_mesh, which runs assimp in its child process. Loading
// must end in a mesh or an Error (an importer that aborts is one); a loaded mesh then gets
// its tree built and a few queries, which must return finite distances equal to trying every
// triangle.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "mesh/mesh_loader.h"
#include "mesh/mesh_query.h"
#include "snookie/error.h"
#include "tests/support/mesh_reference.h"

namespace {

// One scratch folder per fuzzing process (libFuzzer's -fork and -jobs run several).
const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() /
                              ("snookie_mesh_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* kFormats[] = {"obj", "stl", "ply", "off", "gltf", "glb"};
  const std::filesystem::path file = scratch() / (std::string("input.") + kFormats[data[0] % 6]);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    if (!out) std::abort();  // the scratch folder must be writable
  }
  snookie::mesh::MeshLimits limits;
  limits.max_triangles = 200000;  // keeps one input's work bounded
  limits.import_timeout = 10;     // [s] below the fuzzer's 30 s timeout: a looping importer is
                                  // an input error, as it is for users
  try {
    auto mesh = std::make_shared<const snookie::mesh::TriangleMesh>(
        snookie::mesh::load_mesh(file, {}, limits));
    const snookie::mesh::MeshQuery q(mesh);
    const snookie::math::Vec3 c = q.bounding_center();
    const double r = q.bounding_radius();
    for (const snookie::math::Vec3& p :
         {c, snookie::math::Vec3(c + snookie::math::Vec3(r, 0, 0)),
          snookie::math::Vec3(c - snookie::math::Vec3(0, 2 * r, r))}) {
      const snookie::mesh::NearestPoint n = q.nearest(p);
      if (!std::isfinite(n.distance) || n.triangle < 0) std::abort();
      // The tree's float bounds must never prune the nearest triangle: the same smallest
      // squared distance as trying every triangle, to the bit.
      if ((p - n.point).squaredNorm() != snookie::mesh::smallest_distance2_brute_force(*mesh, p))
        std::abort();
    }
  } catch (const snookie::Error&) {
  }
  return 0;
}
