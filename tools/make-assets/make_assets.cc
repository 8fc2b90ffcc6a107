// Writes the project's obstacle meshes into a folder (by default assets/): a boulder, a pillar
// with a rounded top, a pipe and a tank with an opening, so that they can be rebuilt from
// source. Deterministic: the same program writes the same files.
//
//   make_assets [DIR]            the assets/ meshes
//   make_assets DIR --seabed     only seabed.stl, a million triangles (not kept in the tree)
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "tests/support/mesh_writer.h"
#include "tests/support/shapes.h"

namespace {

namespace fs = std::filesystem;
using snookie::math::Vec3;
using snookie::mesh::TriangleMesh;

constexpr double kPi = std::numbers::pi;

// A closed profile in the (r, z) half plane, revolved about the z axis in `segments` steps.
// Profile points on the axis (r = 0) become single pole vertices; segments along the axis are
// skipped. The triangles are turned to face outwards afterwards.
TriangleMesh revolve(const std::vector<std::pair<double, double>>& profile, int segments,
                     const char* name) {
  TriangleMesh m;
  m.name = name;
  std::vector<std::vector<int>> rings;  // per profile point: vertex indices around
  for (const auto& [r, z] : profile) {
    std::vector<int> ring;
    if (r == 0) {
      ring.assign(static_cast<std::size_t>(segments), static_cast<int>(m.vertices.size()));
      m.vertices.emplace_back(0, 0, z);
    } else {
      for (int k = 0; k < segments; ++k) {
        const double phi = 2 * kPi * k / segments;
        ring.push_back(static_cast<int>(m.vertices.size()));
        m.vertices.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
      }
    }
    rings.push_back(std::move(ring));
  }
  const std::size_t n = profile.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (profile[i].first == 0 && profile[j].first == 0) continue;
    for (int k = 0; k < segments; ++k) {
      const auto k0 = static_cast<std::size_t>(k),
                 k1 = static_cast<std::size_t>((k + 1) % segments);
      const int a = rings[i][k0], b = rings[i][k1], c = rings[j][k1], d = rings[j][k0];
      if (a != b) m.triangles.push_back({a, b, c});
      if (c != d) m.triangles.push_back({a, c, d});
    }
  }
  snookie::mesh::classify(m);
  return m;
}

// Smooth noise on the unit sphere: a sum of a few fixed plane waves.
double lumps(const Vec3& u) {
  const Vec3 dirs[] = {{0.8, 0.3, 0.52},
                       {-0.2, 0.9, 0.39},
                       {0.4, -0.5, 0.77},
                       {-0.7, -0.6, 0.38},
                       {0.1, 0.2, -0.97}};
  const double freq[] = {2.1, 3.3, 4.7, 6.1, 8.3};
  const double amp[] = {0.12, 0.08, 0.05, 0.03, 0.02};
  const double phase[] = {0.3, 1.7, 2.9, 4.1, 5.3};
  double s = 0;
  for (int i = 0; i < 5; ++i)
    s += amp[i] * std::sin(freq[i] * dirs[i].normalized().dot(u) + phase[i]);
  return s;
}

TriangleMesh boulder() {
  // An icosphere of radius 0.4 m, its vertices moved along their radius: star-shaped, so it
  // stays closed and free of self-intersections. Flattened a little at the bottom.
  TriangleMesh m = snookie::mesh::icosphere(1.0, 4);
  for (Vec3& v : m.vertices) {
    const Vec3 u = v.normalized();
    double r = 0.4 * (1 + lumps(u));
    if (u.z() < -0.5) r *= 0.85 + 0.15 * (1 + u.z()) / 0.5;
    v = r * u;
    v.z() *= 0.8;
  }
  m.name = "boulder";
  return m;
}

TriangleMesh pillar() {
  // Radius 0.15 m, 1.5 m of straight side from z = 0, then a hemisphere; written in millimetres.
  const double R = 150, H = 1500;
  std::vector<std::pair<double, double>> p = {{0, 0}, {R, 0}};
  const int arc = 16;
  for (int i = 0; i <= arc; ++i) {
    const double a = 0.5 * kPi * i / arc;
    p.emplace_back(i == arc ? 0.0 : R * std::cos(a), H + R * std::sin(a));
  }
  return revolve(p, 64, "pillar");
}

TriangleMesh pipe() {
  // A closed annulus: outer radius 0.30 m, inner 0.25 m, 2 m long along z.
  return revolve({{0.25, 0}, {0.30, 0}, {0.30, 2.0}, {0.25, 2.0}}, 96, "pipe");
}

TriangleMesh tank() {
  // A cylindrical tank open at z = 3 m: inner radius 0.95 m, walls and bottom 5 cm thick.
  const double R = 1.0, t = 0.05, L = 3.0;
  return revolve({{0, 0}, {R, 0}, {R, L}, {R - t, L}, {R - t, t}, {0, t}}, 96, "tank");
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::path("assets");
  if (argc > 2 && std::string(argv[2]) == "--seabed") {
    // A million-triangle fractal seabed, 40 m square about 4 m deep (binary STL, 50 MB, read
    // in process): too large to keep in the tree; written on request for large worlds.
    try {
      fs::create_directories(dir);
      snookie::mesh::write_stl(snookie::mesh::fractal_seabed(707, 40, -4, 0.6, 1),
                               dir / "seabed.stl", /*binary=*/true);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "make_assets: %s\n", e.what());
      return 1;
    }
    std::printf("wrote seabed.stl to %s\n", dir.string().c_str());
    return 0;
  }
  try {
    fs::create_directories(dir);
    snookie::mesh::write_obj(boulder(), dir / "boulder.obj");
    snookie::mesh::write_stl(pillar(), dir / "pillar.stl", /*binary=*/true);
    snookie::mesh::write_ply(pipe(), dir / "pipe.ply");
    snookie::mesh::write_obj(tank(), dir / "tank.obj");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_assets: %s\n", e.what());
    return 1;
  }
  std::printf("wrote boulder.obj, pillar.stl, pipe.ply, tank.obj to %s\n", dir.string().c_str());
  return 0;
}
