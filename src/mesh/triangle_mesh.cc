#include "mesh/triangle_mesh.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <numbers>
#include <optional>

#include "mesh/huge_pages.h"
#include "mesh/ray_winding.h"
#include "snookie/error.h"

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
  throw Error(mesh.source.empty() ? mesh.name : mesh.source, 0, 0, "", message);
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
    while (table[h] >= 0 && !(key_of(kept[static_cast<std::size_t>(table[h])]) == key))
      h = (h + 1) & mask;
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
      if (k >= 0 && static_cast<std::size_t>(k) < remap.size())
        k = remap[static_cast<std::size_t>(k)];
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
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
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
  // Each vertex's edges by (end, tri), sorted as pairs.
  std::vector<std::pair<int, int>> edges;
  for (std::size_t v = 0; v < nv; ++v) {
    const auto first = static_cast<std::size_t>(e.start[v]),
               last = static_cast<std::size_t>(e.start[v + 1]);
    edges.clear();
    for (std::size_t h = first; h < last; ++h) edges.emplace_back(e.end[h], e.tri[h]);
    std::sort(edges.begin(), edges.end());
    for (std::size_t h = first; h < last; ++h)
      e.end[h] = edges[h - first].first, e.tri[h] = edges[h - first].second;
  }
  return e;
}

std::pair<int, int> OutgoingEdges::between(int from, int to) const {
  const auto first = end.begin() + start[static_cast<std::size_t>(from)];
  const auto last = end.begin() + start[static_cast<std::size_t>(from) + 1];
  const auto [lo, hi] = std::equal_range(first, last, to);
  return {static_cast<int>(lo - end.begin()), static_cast<int>(hi - end.begin())};
}

namespace {

// Whether every index names a vertex.
bool indices_valid(const TriangleMesh& mesh) {
  const std::size_t nv = mesh.vertices.size();
  for (const auto& t : mesh.triangles) {
    for (const int k : t) {
      if (k < 0 || static_cast<std::size_t>(k) >= nv) return false;
    }
  }
  return true;
}

// A directed edge used twice means two triangles disagree on orientation or a third triangle
// shares the edge; every directed edge needs its reverse exactly once.
bool every_edge_has_one_reverse(const OutgoingEdges& e) {
  auto count = [&](int from, int to) {
    const auto [first, last] = e.between(from, to);
    return last - first;
  };
  for (std::size_t v = 0; v + 1 < e.start.size(); ++v) {
    for (int h = e.start[v]; h < e.start[v + 1]; ++h) {
      const int to = e.end[static_cast<std::size_t>(h)];
      if (count(static_cast<int>(v), to) != 1 || count(to, static_cast<int>(v)) != 1) return false;
    }
  }
  return true;
}

}  // namespace

bool is_closed(const TriangleMesh& mesh) {
  if (mesh.triangles.empty() || !indices_valid(mesh)) return false;  // not a valid mesh at all
  return every_edge_has_one_reverse(outgoing_edges(mesh));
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

namespace {

// The solid angle triangle t subtends at p (Van Oosterom and Strackee: tan(Ω/2)).
double solid_angle(const TriangleMesh& mesh, std::size_t t, const Vec3& p) {
  const auto& tri = mesh.triangles[t];
  const Vec3 a = mesh.vertices[static_cast<std::size_t>(tri[0])] - p;
  const Vec3 b = mesh.vertices[static_cast<std::size_t>(tri[1])] - p;
  const Vec3 c = mesh.vertices[static_cast<std::size_t>(tri[2])] - p;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  return 2 * std::atan2(num, den);
}

// The winding number of the triangles `tris` about p.
double winding_number(const TriangleMesh& mesh, const std::vector<int>& tris, const Vec3& p) {
  double omega = 0;
  for (const int t : tris) omega += solid_angle(mesh, static_cast<std::size_t>(t), p);
  return omega / (4 * std::numbers::pi);
}

// An edge-connected part of a closed mesh.
struct Part {
  std::vector<int> tris;
  Vec3 lo, hi;        // box of its triangles' corners
  double volume = 0;  // enclosed, signed
  int depth = 0;      // how many other parts hold it
};

// The parts of a closed mesh: triangles joined across their shared edges (union-find; in a
// closed mesh each directed edge has exactly one reverse).
std::vector<Part> parts_of(const TriangleMesh& mesh, const OutgoingEdges& e) {
  const std::size_t nt = mesh.triangles.size();
  std::vector<int> parent(nt);
  for (std::size_t t = 0; t < nt; ++t) parent[t] = static_cast<int>(t);
  auto root = [&](int t) {
    while (parent[static_cast<std::size_t>(t)] != t) {
      t = parent[static_cast<std::size_t>(t)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(t)])];
    }
    return t;
  };
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    for (int h = e.start[v]; h < e.start[v + 1]; ++h) {
      const auto [first, last] = e.between(e.end[static_cast<std::size_t>(h)], static_cast<int>(v));
      for (int r = first; r < last; ++r) {
        const int a = root(e.tri[static_cast<std::size_t>(h)]),
                  b = root(e.tri[static_cast<std::size_t>(r)]);
        if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
  }
  std::vector<int> index(nt, -1);
  std::vector<Part> parts;
  for (std::size_t t = 0; t < nt; ++t) {
    const auto r = static_cast<std::size_t>(root(static_cast<int>(t)));
    if (index[r] < 0) index[r] = static_cast<int>(parts.size()), parts.emplace_back();
    parts[static_cast<std::size_t>(index[r])].tris.push_back(static_cast<int>(t));
  }
  return parts;
}

// The parts' boxes in a tree (median splits of their centres), for the parts whose boxes hold a
// given box: a file of many small parts would otherwise compare every pair of them (a cloud of
// 97 336 cubes took 16 s to classify).
class PartBoxTree {
 public:
  explicit PartBoxTree(const std::vector<Part>& parts) : parts_(parts), order_(parts.size()) {
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
    nodes_.resize(1);
    build(0, 0, order_.size());
  }
  // Calls f(j) for every part j whose box holds [lo, hi].
  template <typename F>
  void holding(const Vec3& lo, const Vec3& hi, F&& f) const {
    std::vector<std::size_t> stack{0};
    while (!stack.empty()) {
      const Node& node = nodes_[stack.back()];
      stack.pop_back();
      if (!holds(node.lo, node.hi, lo, hi)) continue;
      if (node.left == 0) {
        for (std::size_t k = node.begin; k < node.end; ++k) {
          const Part& part = parts_[order_[k]];
          if (holds(part.lo, part.hi, lo, hi)) f(order_[k]);
        }
      } else {
        stack.push_back(node.left);
        stack.push_back(node.left + 1);
      }
    }
  }

 private:
  static constexpr std::size_t kLeaf = 4;
  struct Node {
    Vec3 lo, hi;
    std::size_t begin, end;  // a leaf's parts, order_[begin, end)
    std::size_t left = 0;    // children left and left + 1; 0 for a leaf
  };
  static bool holds(const Vec3& olo, const Vec3& ohi, const Vec3& lo, const Vec3& hi) {
    return (olo.array() <= lo.array()).all() && (ohi.array() >= hi.array()).all();
  }
  // Fills node `at` with the parts order_[begin, end), and its children after it.
  void build(std::size_t at, std::size_t begin, std::size_t end) {
    Vec3 lo = parts_[order_[begin]].lo, hi = parts_[order_[begin]].hi;
    Vec3 clo = (lo + hi) / 2, chi = clo;  // box of the parts' centres
    for (std::size_t k = begin; k < end; ++k) {
      const Part& part = parts_[order_[k]];
      lo = lo.cwiseMin(part.lo), hi = hi.cwiseMax(part.hi);
      const Vec3 centre = (part.lo + part.hi) / 2;
      clo = clo.cwiseMin(centre), chi = chi.cwiseMax(centre);
    }
    nodes_[at] = {lo, hi, begin, end, 0};
    if (end - begin <= kLeaf) return;
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const std::size_t mid = begin + (end - begin) / 2;
    const auto first = order_.begin();
    std::nth_element(
        first + static_cast<std::ptrdiff_t>(begin), first + static_cast<std::ptrdiff_t>(mid),
        first + static_cast<std::ptrdiff_t>(end), [&](std::size_t x, std::size_t y) {
          return parts_[x].lo[axis] + parts_[x].hi[axis] < parts_[y].lo[axis] + parts_[y].hi[axis];
        });
    // The two children side by side, so that a node names only the first.
    const std::size_t left = nodes_.size();
    nodes_.resize(left + 2);
    nodes_[at].left = left;
    build(left, begin, mid);
    build(left + 1, mid, end);
  }

  const std::vector<Part>& parts_;
  std::vector<std::size_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace

void classify(TriangleMesh& mesh) {
  mesh.closed = false;
  if (mesh.triangles.empty() || !indices_valid(mesh)) return;
  const OutgoingEdges e = outgoing_edges(mesh);
  if (!every_edge_has_one_reverse(e)) return;
  mesh.closed = true;
  std::vector<Part> parts = parts_of(mesh, e);
  for (Part& part : parts) {
    // Tetrahedra from a corner of the part keep the sum well conditioned far from the origin.
    const Vec3 o = mesh.vertices[static_cast<std::size_t>(
        mesh.triangles[static_cast<std::size_t>(part.tris[0])][0])];
    part.lo = part.hi = o;
    double six_v = 0, magnitude = 0;
    for (const int t : part.tris) {
      const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
      const Vec3 a = mesh.vertices[static_cast<std::size_t>(tri[0])] - o;
      const Vec3 b = mesh.vertices[static_cast<std::size_t>(tri[1])] - o;
      const Vec3 c = mesh.vertices[static_cast<std::size_t>(tri[2])] - o;
      const double term = a.dot(b.cross(c));
      six_v += term, magnitude += std::abs(term);
      for (const int k : tri) {
        const Vec3& v = mesh.vertices[static_cast<std::size_t>(k)];
        part.lo = part.lo.cwiseMin(v), part.hi = part.hi.cwiseMax(v);
      }
    }
    // A sheet welded to its own back (each triangle twice, once per side) passes the edge test,
    // but its tetrahedra cancel to rounding: it encloses nothing.
    if (!(std::abs(six_v) > 1e-9 * magnitude)) {
      mesh.closed = false;
      return;
    }
    part.volume = six_v / 6;
  }
  if (parts.size() > 1) {
    // Which parts hold which: a tree of the parts' boxes gives each part the few whose boxes
    // hold its box, and the ray counts decide (their solid angles where no ray is certain).
    const PartBoxTree boxes(parts);
    std::vector<std::unique_ptr<RayWinding>> rays(parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) {
      Part& inner = parts[i];
      // Up to eight corners spread over the part's triangles.
      std::vector<Vec3> probes;
      const std::size_t n = inner.tris.size(), step = std::max<std::size_t>(1, n / 8);
      for (std::size_t k = 0; k < n && probes.size() < 8; k += step) {
        probes.push_back(mesh.vertices[static_cast<std::size_t>(
            mesh.triangles[static_cast<std::size_t>(inner.tris[k])][k % 3])]);
      }
      boxes.holding(inner.lo, inner.hi, [&](std::size_t j) {
        if (j == i) return;
        const Part& outer = parts[j];
        if (!rays[j]) rays[j] = std::make_unique<RayWinding>(mesh, outer.tris);
        const bool holds = std::all_of(probes.begin(), probes.end(), [&](const Vec3& p) {
          const std::optional<int> w = (*rays[j])(p);
          return w ? *w != 0 : std::abs(winding_number(mesh, outer.tris, p)) > 0.5;
        });
        inner.depth += holds;
      });
    }
  }
  for (const Part& part : parts) {
    const bool outwards = part.depth % 2 == 0;
    if ((part.volume > 0) == outwards) continue;
    for (const int t : part.tris)
      std::swap(mesh.triangles[static_cast<std::size_t>(t)][1],
                mesh.triangles[static_cast<std::size_t>(t)][2]);
  }
}

double winding_number(const TriangleMesh& mesh, const Vec3& p) {
  double omega = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) omega += solid_angle(mesh, t, p);
  return omega / (4 * std::numbers::pi);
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
                             "corrupted file?)",
                             i, v.x(), v.y(), v.z(), limits.max_coordinate));
    }
  }
  const auto n = static_cast<long long>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (const int k : mesh.triangles[i]) {
      if (k < 0 || k >= n) {
        fail(mesh,
             fmt::format("triangle {} refers to vertex {}; expected an index below {}", i, k, n));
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
    fail(mesh,
         fmt::format("all {} triangles have zero area; expected at least one with an area", total));
  }
  // Unreferenced vertices are harmless: the query and Bullet see only triangles.
  (void)dropped;
  classify(mesh);
}

}  // namespace snookie::mesh
