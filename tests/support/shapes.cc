#include "tests/support/shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

namespace snookie::mesh {

using math::Vec3;

TriangleMesh icosphere(double radius, int subdivisions) {
  TriangleMesh m;
  m.name = "icosphere";
  const double t = (1 + std::sqrt(5.0)) / 2;  // golden ratio: the icosahedron's corners
  m.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& v : m.vertices) v.normalize();
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::unordered_map<std::uint64_t, int> midpoint;
    auto mid = [&](int a, int b) {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
                                static_cast<std::uint32_t>(std::max(a, b));
      const auto [it, inserted] = midpoint.try_emplace(key, static_cast<int>(m.vertices.size()));
      if (inserted) {
        m.vertices.push_back(
            (m.vertices[static_cast<std::size_t>(a)] + m.vertices[static_cast<std::size_t>(b)])
                .normalized());
      }
      return it->second;
    };
    std::vector<std::array<int, 3>> finer;
    finer.reserve(4 * m.triangles.size());
    for (const auto& f : m.triangles) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    m.triangles = std::move(finer);
  }
  for (Vec3& v : m.vertices) v *= radius;
  m.closed = true;
  return m;
}

SphereDeparture sphere_departure(const TriangleMesh& mesh, double radius) {
  SphereDeparture d;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[static_cast<std::size_t>(t[0])],
               &b = mesh.vertices[static_cast<std::size_t>(t[1])],
               &c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Vec3 n = (b - a).cross(c - a).normalized();
    d.gap = std::max(d.gap, radius - n.dot(a));
    for (const Vec3* v : {&a, &b, &c})
      d.spread = std::max(d.spread, std::acos(std::min(1.0, n.dot(v->normalized()))));
  }
  return d;
}

TriangleMesh box_mesh(const Vec3& h) {
  TriangleMesh m;
  m.name = "box";
  for (int i = 0; i < 8; ++i) {
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  m.triangles = {{0, 2, 3}, {0, 3, 1},   // -z
                 {4, 5, 7}, {4, 7, 6},   // +z
                 {0, 1, 5}, {0, 5, 4},   // -y
                 {2, 6, 7}, {2, 7, 3},   // +y
                 {0, 4, 6}, {0, 6, 2},   // -x
                 {1, 3, 7}, {1, 7, 5}};  // +x
  m.closed = true;
  return m;
}

TriangleMesh cylinder_mesh(double radius, double half_height, int sectors) {
  TriangleMesh m;
  m.vertices = {{0, 0, half_height}, {0, 0, -half_height}};
  for (int i = 0; i < sectors; ++i) {
    const double a = 2 * std::numbers::pi * i / sectors;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), half_height);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -half_height);
  }
  for (int i = 0; i < sectors; ++i) {
    const int t0 = 2 + 2 * i, b0 = t0 + 1, t1 = 2 + 2 * ((i + 1) % sectors), b1 = t1 + 1;
    m.triangles.push_back({0, t0, t1});
    m.triangles.push_back({1, b1, b0});
    m.triangles.push_back({b0, b1, t1});
    m.triangles.push_back({b0, t1, t0});
  }
  m.closed = true;
  return m;
}

namespace {

// A lattice value in [-1, 1] from a hash of (octave, i, j, seed): SplitMix64's finaliser.
double lattice(int octave, long i, long j, unsigned long long seed) {
  unsigned long long x = seed ^ (static_cast<unsigned long long>(octave) << 58) ^
                         (static_cast<unsigned long long>(i) * 0x9e3779b97f4a7c15ULL) ^
                         (static_cast<unsigned long long>(j) * 0xc2b2ae3d27d4eb4fULL);
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * 0x1.0p-52 - 1.0;
}

double smooth(double t) { return t * t * (3 - 2 * t); }

}  // namespace

double fractal_seabed_height(double x, double y, double size, double depth, double relief,
                             unsigned long long seed) {
  double h = 0, amplitude = 1, total = 0, frequency = 4 / size;  // 4 bumps across at first
  for (int octave = 0; octave < 6; ++octave) {
    const double u = x * frequency, v = y * frequency;
    const double fu = std::floor(u), fv = std::floor(v);
    const long i = static_cast<long>(fu), j = static_cast<long>(fv);
    const double su = smooth(u - fu), sv = smooth(v - fv);
    const double a = lattice(octave, i, j, seed), b = lattice(octave, i + 1, j, seed);
    const double c = lattice(octave, i, j + 1, seed), d = lattice(octave, i + 1, j + 1, seed);
    h += amplitude * ((a + (b - a) * su) + ((c + (d - c) * su) - (a + (b - a) * su)) * sv);
    total += amplitude;
    amplitude *= 0.55;
    frequency *= 2;
  }
  return depth + relief * h / total;
}

TriangleMesh fractal_seabed(int cells, double size, double depth, double relief,
                            unsigned long long seed) {
  TriangleMesh m;
  m.name = "seabed";
  const int n = cells + 1;
  m.vertices.reserve(static_cast<size_t>(n) * static_cast<size_t>(n));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = -0.5 * size + size * i / cells, y = -0.5 * size + size * j / cells;
      m.vertices.emplace_back(x, y, fractal_seabed_height(x, y, size, depth, relief, seed));
    }
  }
  m.triangles.reserve(2 * static_cast<size_t>(cells) * static_cast<size_t>(cells));
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const int v00 = j * n + i, v10 = v00 + 1, v01 = v00 + n, v11 = v01 + 1;
      m.triangles.push_back({v00, v10, v11});  // counter-clockwise seen from above
      m.triangles.push_back({v00, v11, v01});
    }
  }
  m.closed = false;
  return m;
}

}  // namespace snookie::mesh
