#include "mesh/triangle_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "mesh/huge_pages.h"
#include "world/input_error.h"

namespace snookie::mesh {
namespace {

using math::Vec3;

// Corners this close to collinear, relative to the longest edge squared, make a zero-area
// triangle: its normal is noise.
constexpr double kDegenerateRatio = 1e-12;

struct VertexKey {
  std::uint64_t x, y, z;
  bool operator==(const VertexKey&) const = default;
};

struct VertexKeyHash {
  std::size_t operator()(const VertexKey& k) const {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ULL;
    h ^= (k.y + 0x632BE59BD9B4E019ULL + (h << 6) + (h >> 2)) * 0xBF58476D1CE4E5B9ULL;
    h ^= (k.z + 0x94D049BB133111EBULL + (h << 6) + (h >> 2)) * 0x94D049BB133111EBULL;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

std::uint64_t bits(double v) {
  if (v == 0) v = 0;  // -0 and +0 are the same position
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

[[noreturn]] void fail(const TriangleMesh& mesh, const std::string& message) {
  throw world::InputError(mesh.source.empty() ? mesh.name : mesh.source, 0, 0, "", message);
}

}  // namespace

std::size_t weld_vertices(TriangleMesh& mesh) {
  // An open-addressing table (linear probing, at most half full) of indices into `kept`, whose
  // coordinates are the keys: no node per vertex, which matters at the millions of corners of
  // a large STL file. It starts at a quarter of the corners and doubles when half full: an STL
  // file repeats each vertex about six times, and a table sized for the unique vertices stays
  // in cache where one sized for every corner would not.
  const std::size_t n = mesh.vertices.size();
  std::size_t size = 16;
  while (size < n / 4) size *= 2;
  std::vector<int> table;
  reserve_huge(table, size);
  table.assign(size, -1);
  std::vector<int> remap;
  reserve_huge(remap, n);
  remap.resize(n);
  std::vector<Vec3> kept;
  reserve_huge(kept, n);
  const VertexKeyHash hash;
  auto key_of = [](const Vec3& v) { return VertexKey{bits(v.x()), bits(v.y()), bits(v.z())}; };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& v = mesh.vertices[i];
    const VertexKey key = key_of(v);
    std::size_t mask = table.size() - 1;
    std::size_t h = hash(key) & mask;
    while (table[h] >= 0 && !(key_of(kept[static_cast<std::size_t>(table[h])]) == key)) h = (h + 1) & mask;
    if (table[h] < 0) {
      if (2 * (kept.size() + 1) > table.size()) {
        // Half full: the kept vertices, which are all distinct, go into a table twice the size.
        std::vector<int> larger;
        reserve_huge(larger, 2 * table.size());
        larger.assign(2 * table.size(), -1);
        table.swap(larger);
        mask = table.size() - 1;
        for (std::size_t j = 0; j < kept.size(); ++j) {
          std::size_t g = hash(key_of(kept[j])) & mask;
          while (table[g] >= 0) g = (g + 1) & mask;
          table[g] = static_cast<int>(j);
        }
        h = hash(key) & mask;
        while (table[h] >= 0) h = (h + 1) & mask;
      }
      table[h] = static_cast<int>(kept.size());
      kept.push_back(v);
    }
    remap[i] = table[h];
  }
  const std::size_t merged = n - kept.size();
  for (auto& t : mesh.triangles) {
    for (int& k : t) {
      if (k >= 0 && static_cast<std::size_t>(k) < remap.size()) k = remap[static_cast<std::size_t>(k)];
    }
  }
  mesh.vertices = std::move(kept);
  return merged;
}

std::size_t drop_degenerate_triangles(TriangleMesh& mesh) {
  const std::size_t before = mesh.triangles.size();
  std::erase_if(mesh.triangles, [&](const std::array<int, 3>& t) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return true;
    const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    return !((b - a).cross(c - a).norm() > kDegenerateRatio * longest);
  });
  return before - mesh.triangles.size();
}

OutgoingEdges outgoing_edges(const TriangleMesh& mesh) {
  const std::size_t nv = mesh.vertices.size(), nh = 3 * mesh.triangles.size();
  OutgoingEdges e;
  reserve_huge(e.start, nv + 1);
  e.start.assign(nv + 1, 0);
  for (const auto& t : mesh.triangles) {
    for (const int k : t) ++e.start[static_cast<std::size_t>(k) + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) e.start[v + 1] += e.start[v];
  reserve_huge(e.end, nh);
  reserve_huge(e.tri, nh);
  e.end.resize(nh);
  e.tri.resize(nh);
  std::vector<int> fill;
  reserve_huge(fill, nv);
  fill.assign(e.start.begin(), e.start.end() - 1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (std::size_t k = 0; k < 3; ++k) {
      const auto h = static_cast<std::size_t>(fill[static_cast<std::size_t>(tri[k])]++);
      e.end[h] = tri[(k + 1) % 3];
      e.tri[h] = static_cast<int>(t);
    }
  }
  return e;
}

bool is_closed(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  const std::size_t nv = mesh.vertices.size();
  for (const auto& t : mesh.triangles) {
    for (const int k : t) {
      if (k < 0 || static_cast<std::size_t>(k) >= nv) return false;  // not a valid mesh at all
    }
  }
  const OutgoingEdges e = outgoing_edges(mesh);
  auto count = [&](int from, int to) {
    return std::count(e.end.begin() + e.start[static_cast<std::size_t>(from)],
                      e.end.begin() + e.start[static_cast<std::size_t>(from) + 1], to);
  };
  // A directed edge used twice means two triangles disagree on orientation or a third triangle
  // shares the edge; every directed edge needs its reverse exactly once.
  for (std::size_t v = 0; v < nv; ++v) {
    for (int h = e.start[v]; h < e.start[v + 1]; ++h) {
      const int to = e.end[static_cast<std::size_t>(h)];
      if (count(static_cast<int>(v), to) != 1 || count(to, static_cast<int>(v)) != 1) return false;
    }
  }
  return true;
}

double signed_volume(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return 0;
  // Tetrahedra from a point on the mesh keep the sum well conditioned far from the origin (a
  // corner of a triangle: a vertex no triangle uses may lie anywhere).
  const Vec3 o = mesh.vertices[static_cast<std::size_t>(mesh.triangles.front()[0])];
  double six_v = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[static_cast<std::size_t>(t[0])] - o;
    const Vec3 b = mesh.vertices[static_cast<std::size_t>(t[1])] - o;
    const Vec3 c = mesh.vertices[static_cast<std::size_t>(t[2])] - o;
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6;
}

void classify(TriangleMesh& mesh) {
  mesh.closed = is_closed(mesh);
  if (!mesh.closed) return;
  const double volume = signed_volume(mesh);
  // A sheet welded to its own back (each triangle twice, once per side) passes the edge test
  // but encloses nothing: it has no inside.
  // The extent of the triangles' corners: a vertex left over from a dropped zero-area
  // triangle, far off, must not make a closed mesh look flat.
  Vec3 lo = mesh.vertices[static_cast<std::size_t>(mesh.triangles.front()[0])], hi = lo;
  for (const auto& t : mesh.triangles) {
    for (const int k : t) {
      const Vec3& v = mesh.vertices[static_cast<std::size_t>(k)];
      lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    }
  }
  const double extent = (hi - lo).norm();
  if (!(std::abs(volume) > 1e-12 * extent * extent * extent)) {
    mesh.closed = false;
    return;
  }
  if (volume < 0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
}

void validate(const TriangleMesh& mesh, const MeshLimits& limits) {
  if (mesh.triangles.empty()) fail(mesh, "the mesh has no triangles; expected at least one");
  if (mesh.triangles.size() > limits.max_triangles) {
    fail(mesh, fmt::format("the mesh has {} triangles; expected at most {}", mesh.triangles.size(),
                           limits.max_triangles));
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Vec3& v = mesh.vertices[i];
    if (!v.allFinite()) {
      fail(mesh, fmt::format("vertex {} is ({}, {}, {}); expected finite coordinates", i, v.x(),
                             v.y(), v.z()));
    }
    if (v.cwiseAbs().maxCoeff() > limits.max_coordinate) {
      fail(mesh, fmt::format("vertex {} is ({}, {}, {}); expected coordinates within ±{:g} (a "
                             "corrupted file?)", i, v.x(), v.y(), v.z(), limits.max_coordinate));
    }
  }
  const auto n = static_cast<long long>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (const int k : mesh.triangles[i]) {
      if (k < 0 || k >= n) {
        fail(mesh, fmt::format("triangle {} refers to vertex {}; expected an index below {}", i, k, n));
      }
    }
  }
}

void prepare(TriangleMesh& mesh, const MeshLimits& limits) {
  validate(mesh, limits);
  weld_vertices(mesh);
  const std::size_t total = mesh.triangles.size();
  const std::size_t dropped = drop_degenerate_triangles(mesh);
  if (mesh.triangles.empty()) {
    fail(mesh, fmt::format("all {} triangles have zero area; expected at least one with an area",
                           total));
  }
  // Unreferenced vertices are harmless: the query and Bullet see only triangles.
  (void)dropped;
  classify(mesh);
}

}  // namespace snookie::mesh
