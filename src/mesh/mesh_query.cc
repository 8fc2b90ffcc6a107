#include "mesh/mesh_query.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <future>
#include <numbers>
#include <stdexcept>
#include <system_error>

#include "mesh/huge_pages.h"
#include "mesh/segment_distance.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace snookie::mesh {
namespace {

using math::Vec3;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Binned surface-area heuristic: enough bins to find a good plane, few enough to be cheap.
constexpr int kBins = 16;
// Past this many binary splits the build falls back to median splits, which halve the count,
// so that the depth stays bounded (and with it the traversal stack) whatever the input.
constexpr int kSahDepth = 64;
// Levels of nodes the tree can have: a part split once at its node has at most half its
// parent's triangles (it was the smaller part), any other was split at least twice, and past
// kSahDepth splits the median halves every part; so at most 31 + (kSahDepth + 31 - 31) / 2.
constexpr int kMaxLevels = 64;
// Triangles from which the pseudo-normals, and half the tree, are worth threads of their own.
constexpr std::size_t kParallelTriangles = 50'000;
// Each visited node pushes at most four entries and pops one.
constexpr int kStackSize = 3 * kMaxLevels + 8;

// A double rounded to a float no larger (down) or no smaller (up): boxes grow, never shrink.
float round_down(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float round_up(double x) {
  float f = static_cast<float>(x);
  if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

const Vec3& corner(const TriangleMesh& m, const std::array<int, 3>& t, int k) {
  return m.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
}

// The angle of the triangle at corner k [rad].
double corner_angle(const Vec3& at, const Vec3& u, const Vec3& v) {
  const Vec3 e1 = u - at, e2 = v - at;
  return std::atan2(e1.cross(e2).norm(), e1.dot(e2));
}

// Squared lower bounds on the distances from q to a node's four children into d2, and a bit
// mask of those below `bound`: for each child the larger of the distances to its axis-aligned
// and to its oriented box. With SSE, in float, four children per instruction; otherwise in
// double. Either way the bound never exceeds the true distance:
// - The oriented box's float axes are orthonormal only to rounding. With A the matrix of the
//   axes, the distance it measures is at most |A (q - x)| <= (1 + 4e-7) |q - x| for the
//   nearest point x, which the factor kShrink more than covers.
// - Float arithmetic: q rounded to float, the projections and the differences each round by
//   a few units of 2^-24 of |q|_1 plus the size of the box's coordinates (at most the
//   bounding radius, as both are relative to the centre); the margin of 8·2^-24·(|q|_1 +
//   scale) is taken off every per-axis distance before it is squared, and the squares' own
//   rounding is within kShrink. That needs the squares to be normal floats: subnormal ones
//   (below 2^-126) round by a fixed 2^-150 instead. So the boxes and q are in units of the
//   mesh's size (box_scale_, a power of two: exact), where a square is subnormal only for a
//   point within 1e-19 of the mesh's size of a box; in metres, a mesh 1e-18 to 1e-24 m across
//   had up to 169 of 3 000 queries return a triangle farther than the nearest.
// - Each per-axis distance is capped at 1e18 so that its square cannot overflow; a capped
//   bound is still a bound, and an unused slot is masked out by its empty box.
// - In double, the projections' rounding is covered by the intervals' padding near the mesh
//   and by kShrink far from it.
constexpr double kShrink = 1 - 1e-6;
#if defined(__SSE2__)
struct QueryPoint {
  __m128 q[3];
  __m128 margin;
  QueryPoint(const Vec3& p, double scale) {
    for (int k = 0; k < 3; ++k) q[k] = _mm_set1_ps(static_cast<float>(p[k]));
    margin = _mm_set1_ps(static_cast<float>(8 * std::ldexp(p.lpNorm<1>() + scale, -24)));
  }
};
template <typename Node, typename Oriented>
unsigned child_distances2(const Node& node, const Oriented& o, const QueryPoint& f, double bound,
                          double* d2) {
  const __m128 zero = _mm_setzero_ps(), cap = _mm_set1_ps(1e18f);
  // The distance beyond an interval [lo, hi] of a coordinate x, less the margin, in [0, cap].
  auto beyond = [&](__m128 x, const float* lo, const float* hi) {
    const __m128 d = _mm_max_ps(_mm_sub_ps(_mm_load_ps(lo), x), _mm_sub_ps(x, _mm_load_ps(hi)));
    return _mm_min_ps(_mm_max_ps(_mm_sub_ps(d, f.margin), zero), cap);
  };
  __m128 box = zero, oriented = zero;
  for (int k = 0; k < 3; ++k) {
    const __m128 d = beyond(f.q[k], node.lo[k], node.hi[k]);
    box = _mm_add_ps(box, _mm_mul_ps(d, d));
    __m128 pr = _mm_mul_ps(_mm_load_ps(o.axis[k][0]), f.q[0]);
    pr = _mm_add_ps(pr, _mm_mul_ps(_mm_load_ps(o.axis[k][1]), f.q[1]));
    pr = _mm_add_ps(pr, _mm_mul_ps(_mm_load_ps(o.axis[k][2]), f.q[2]));
    const __m128 e = beyond(pr, o.lo[k], o.hi[k]);
    oriented = _mm_add_ps(oriented, _mm_mul_ps(e, e));
  }
  const __m128 used = _mm_cmple_ps(_mm_load_ps(node.lo[0]), _mm_load_ps(node.hi[0]));
  const __m128 sum =
      _mm_mul_ps(_mm_max_ps(box, oriented), _mm_set1_ps(static_cast<float>(kShrink)));
  const __m128d s01 = _mm_cvtps_pd(sum), s23 = _mm_cvtps_pd(_mm_movehl_ps(sum, sum));
  _mm_storeu_pd(d2, s01);
  _mm_storeu_pd(d2 + 2, s23);
  const __m128d limit = _mm_set1_pd(bound);
  const auto below = static_cast<unsigned>(_mm_movemask_pd(_mm_cmplt_pd(s01, limit)) |
                                           _mm_movemask_pd(_mm_cmplt_pd(s23, limit)) << 2);
  return below & static_cast<unsigned>(_mm_movemask_ps(used));
}
#else
struct QueryPoint {
  Vec3 q;
  QueryPoint(const Vec3& p, double /*scale*/) : q(p) {}
};
template <typename Node, typename Oriented>
unsigned child_distances2(const Node& node, const Oriented& o, const QueryPoint& f, double bound,
                          double* d2) {
  const Vec3& q = f.q;
  unsigned live = 0;
  for (int i = 0; i < 4; ++i) {
    double box = 0, oriented = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::max(std::max(node.lo[k][i] - q[k], q[k] - node.hi[k][i]), 0.0);
      box += d * d;
      const double pr = o.axis[k][0][i] * q[0] + o.axis[k][1][i] * q[1] + o.axis[k][2][i] * q[2];
      const double e = std::max(std::max(o.lo[k][i] - pr, pr - o.hi[k][i]), 0.0);
      oriented += e * e;
    }
    d2[i] = std::max(box, oriented * kShrink);
    if (d2[i] < bound) live |= 1U << i;
  }
  return live;
}
#endif

// The cache lines from p on: both of a node or a triangle.
void prefetch(const void* p, int lines = 2) {
#if defined(__SSE2__)
  for (int i = 0; i < lines; ++i) _mm_prefetch(static_cast<const char*>(p) + 64 * i, _MM_HINT_T0);
#else
  (void)p;
  (void)lines;
#endif
}

}  // namespace

// A float box, for building.
struct MeshQuery::Box {
  float lo[3] = {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                 std::numeric_limits<float>::infinity()};
  float hi[3] = {-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                 -std::numeric_limits<float>::infinity()};
  void grow(const Box& b) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], b.lo[k]), hi[k] = std::max(hi[k], b.hi[k]);
  }
  void grow(const float* p) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  // Half the surface area, which is all the heuristic compares.
  float half_area() const {
    const float x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
    return x * y + y * z + z * x;
  }
};

TrianglePoint closest_point_by_regions(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, Feature::kVertex, 0};
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, Feature::kVertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return {a + (d1 / (d1 - d3)) * ab, Feature::kEdge, 0};
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, Feature::kVertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return {a + (d2 / (d2 - d6)) * ac, Feature::kEdge, 2};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), Feature::kEdge, 1};
  }
  const double denom = 1 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), Feature::kFace, 0};
}

TrianglePoint closest_point_by_candidates(const Vec3& p, const Vec3& a, const Vec3& b,
                                          const Vec3& c) {
  const Vec3* corners[3] = {&a, &b, &c};
  TrianglePoint best;
  double best2 = kInf;
  for (int k = 0; k < 3; ++k) {
    const Vec3& from = *corners[k];
    const Vec3& to = *corners[(k + 1) % 3];
    const Vec3 e = to - from;
    const double t = std::clamp((p - from).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Vec3 q = t == 1 ? to : from + t * e;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best = t == 0   ? TrianglePoint{from, Feature::kVertex, k}
             : t == 1 ? TrianglePoint{to, Feature::kVertex, (k + 1) % 3}
                      : TrianglePoint{q, Feature::kEdge, k};
    }
  }
  const Vec3 n = (b - a).cross(c - a);
  const Vec3 q = p - ((p - a).dot(n) / n.squaredNorm()) * n;
  const bool inside = n.dot((b - a).cross(q - a)) > 0 && n.dot((c - b).cross(q - b)) > 0 &&
                      n.dot((a - c).cross(q - c)) > 0;
  if (inside && (p - q).squaredNorm() < best2) best = {q, Feature::kFace, 0};
  return best;
}

bool is_sliver(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double l2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return (b - a).cross(c - a).squaredNorm() < 1e-6 * l2 * l2;
}

TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                        const Vec3& c) {
  return is_sliver(a, b, c) ? closest_point_by_candidates(p, a, b, c)
                            : closest_point_by_regions(p, a, b, c);
}

struct MeshQuery::BuildItem {
  Box box;     // the triangle's, relative to center_
  float c[3];  // the box's centre, which the splits sort by
  int triangle;
};

// One binary split of a range: how many items went left, and each side's box and box of
// centres.
struct MeshQuery::Split {
  int left = 0;
  Box box[2], cbox[2];
};

// A part of the items, items[first, first + count), with its box and box of centres; `depth`
// counts the binary splits above it, for the median fallback.
struct MeshQuery::Range {
  int first, count, depth;
  Box box, cbox;
};

namespace {

// The boxes of items[first, first + count) and of their centres.
template <typename Item, typename Box>
void range_bounds(const std::vector<Item>& items, int first, int count, Box& box, Box& cbox) {
  box = Box{}, cbox = Box{};
  for (int i = first; i < first + count; ++i) {
    box.grow(items[static_cast<std::size_t>(i)].box);
    cbox.grow(items[static_cast<std::size_t>(i)].c);
  }
}

// Splits items[first, first + count) (count >= 2) in two, in place: by the binned surface-area
// heuristic along the longest extent of the centres, or at the median when `median` (or when
// all the centres coincide). Both sides are non-empty.
template <typename Item, typename Split, typename Box>
Split split_range(std::vector<Item>& items, int first, int count, const Box& cbox, bool median) {
  Split out;
  int axis = 0;
  float extent = cbox.hi[0] - cbox.lo[0];
  for (int k = 1; k < 3; ++k) {
    if (cbox.hi[k] - cbox.lo[k] > extent) axis = k, extent = cbox.hi[k] - cbox.lo[k];
  }
  const auto begin = items.begin() + first, end = begin + count;
  const float scale = extent > 0 ? kBins / extent : 0;
  if (!median && std::isfinite(scale) && scale > 0) {
    const float lo = cbox.lo[axis];
    auto bin_of = [&](const Item& it) {
      return std::clamp(static_cast<int>((it.c[axis] - lo) * scale), 0, kBins - 1);
    };
    int n[kBins] = {};
    Box b[kBins], cb[kBins];
    for (auto it = begin; it != end; ++it) {
      const int k = bin_of(*it);
      ++n[k];
      b[k].grow(it->box);
      cb[k].grow(it->c);
    }
    // Sweeps from both ends: the cost of a plane before bin k is A(left)·N(left) +
    // A(right)·N(right).
    float right_cost[kBins] = {};
    Box acc;
    int m = 0;
    for (int k = kBins - 1; k > 0; --k) {
      acc.grow(b[k]);
      m += n[k];
      right_cost[k] = m > 0 ? acc.half_area() * static_cast<float>(m) : 0;
    }
    acc = Box{};
    m = 0;
    int best = -1;
    float best_cost = std::numeric_limits<float>::infinity();
    for (int k = 1; k < kBins; ++k) {
      acc.grow(b[k - 1]);
      m += n[k - 1];
      if (m == 0 || m == count) continue;
      const float cost = acc.half_area() * static_cast<float>(m) + right_cost[k];
      if (cost < best_cost) best_cost = cost, best = k;
    }
    // The lowest and highest centres fall in the first and last bins, so a plane exists; but
    // its cost is infinite when the areas overflow the float range (a part wider than about
    // 1e19), and then no plane is taken: the part is halved by count below instead.
    if (best > 0) {
      out.left = static_cast<int>(
          std::partition(begin, end, [&](const Item& it) { return bin_of(it) < best; }) - begin);
      for (int k = 0; k < kBins; ++k) {
        out.box[k < best ? 0 : 1].grow(b[k]);
        out.cbox[k < best ? 0 : 1].grow(cb[k]);
      }
      return out;
    }
  }
  // The median by centre along the widest axis (in index order when all centres coincide):
  // both halves are nonempty, so the depth stays logarithmic.
  out.left = count / 2;
  if (extent > 0) {
    std::nth_element(begin, begin + out.left, end,
                     [axis](const Item& x, const Item& y) { return x.c[axis] < y.c[axis]; });
  }
  range_bounds(items, first, out.left, out.box[0], out.cbox[0]);
  range_bounds(items, first + out.left, count - out.left, out.box[1], out.cbox[1]);
  return out;
}

}  // namespace

MeshQuery::MeshQuery(std::shared_ptr<const TriangleMesh> mesh) : mesh_(std::move(mesh)) {
  // The pseudo-normals and the tree read the mesh and write disjoint members: a large mesh has
  // its normals computed on a second thread while this one builds the tree (itself shared with
  // a third below its root). Below that size a thread costs more than it saves.
  std::future<void> normals;
  if (mesh_->triangles.size() >= kParallelTriangles) {
    try {
      normals = std::async(std::launch::async, [this] { compute_normals(); });
    } catch (const std::system_error&) {
      // No thread to be had: one after the other.
    }
  }
  if (!normals.valid()) compute_normals();
  build_tree();
  fit_oriented_boxes();
  if (normals.valid()) normals.get();
  build_bound_grid();
}

void MeshQuery::build_bound_grid() {
  // About a cell per four triangles, at most 32768 (384 kB, which stays in cache), cubes of
  // edge h over the axes along which the box is at least h long; a single layer along the
  // others (a flat mesh gets a square grid).
  const double cells = std::clamp(static_cast<double>(mesh_->triangles.size()) / 4, 8.0, 32768.0);
  const Vec3 extent = (bounds_.hi - bounds_.lo).cwiseMax(1e-12 * std::max(1.0, radius_));
  bool spanned[3] = {true, true, true};
  double h = 0;
  for (bool changed = true; changed;) {
    double volume = 1;
    int axes = 0;
    for (int k = 0; k < 3; ++k) {
      if (spanned[k]) volume *= extent[k], ++axes;
    }
    h = std::pow(volume / cells, 1.0 / axes);
    changed = false;
    for (int k = 0; k < 3; ++k) {
      if (spanned[k] && extent[k] < h && axes > 1) spanned[k] = false, changed = true;
    }
  }
  std::size_t total = 1;
  for (int k = 0; k < 3; ++k) {
    const int n = spanned[k] ? std::clamp(static_cast<int>(std::ceil(extent[k] / h)), 1, 64) : 1;
    grid_cells_[static_cast<std::size_t>(k)] = n;
    grid_scale_[k] = n / extent[k];
    total *= static_cast<std::size_t>(n);
  }
  std::vector<std::array<float, 3>> grid(total);
  // Slabs of z, row by row, each cell warm-started from its neighbour; the float's rounding of
  // each nearest point is kept, the largest of it widens every bound.
  auto fill = [&](int z0, int z1) {
    double slack = 0;
    int row_hint = -1;
    for (int z = z0; z < z1; ++z) {
      for (int y = 0; y < grid_cells_[1]; ++y) {
        int hint = row_hint;
        for (int x = 0; x < grid_cells_[0]; ++x) {
          const NearestPoint n = nearest(grid_center(x, y, z), hint);
          hint = n.triangle;
          if (x == 0) row_hint = hint;
          const Vec3 rel = n.point - center_;
          auto& f = grid[grid_cell(x, y, z)];
          for (int k = 0; k < 3; ++k) f[static_cast<std::size_t>(k)] = static_cast<float>(rel[k]);
          // Rounding to the nearest float moves each coordinate by at most 2^-24 of it (and a
          // subnormal by less than 1e-45). Taken from that bound rather than by reading the
          // floats back: gcc 12 at -O2 vectorises the read-back into the doubles before
          // rounding, and the slack came out too small.
          slack = std::max(slack, std::ldexp(rel.norm(), -24) + 2e-45);
        }
      }
    }
    return slack;
  };
  const int nz = grid_cells_[2];
  std::future<double> upper;
  if (mesh_->triangles.size() >= kParallelTriangles && nz > 1) {
    try {
      upper = std::async(std::launch::async, fill, nz / 2, nz);
    } catch (const std::system_error&) {
      // No thread to be had: one after the other.
    }
  }
  double slack = fill(0, upper.valid() ? nz / 2 : nz);
  if (upper.valid()) slack = std::max(slack, upper.get());
  grid_ = std::move(grid);
  grid_slack_ = slack;
}

std::size_t MeshQuery::grid_cell(int x, int y, int z) const {
  return (static_cast<std::size_t>(z) * static_cast<std::size_t>(grid_cells_[1]) +
          static_cast<std::size_t>(y)) *
             static_cast<std::size_t>(grid_cells_[0]) +
         static_cast<std::size_t>(x);
}

Vec3 MeshQuery::grid_center(int x, int y, int z) const {
  return bounds_.lo +
         Vec3((x + 0.5) / grid_scale_[0], (y + 0.5) / grid_scale_[1], (z + 0.5) / grid_scale_[2]);
}

double MeshQuery::distance_bound(const Vec3& p) const {
  if (grid_.empty()) return kInf;
  int i[3];
  for (int k = 0; k < 3; ++k) {
    const int n = grid_cells_[static_cast<std::size_t>(k)];
    const double x = (p[k] - bounds_.lo[k]) * grid_scale_[k];
    i[k] = x <= 0 ? 0 : x >= n ? n - 1 : static_cast<int>(x);
  }
  // The nearest point of the cell's centre is on the surface: p is no farther from the
  // surface than from it. Widened by the float's rounding of that point, by the rounding of
  // p - center_ and a little more, so that rounding cannot put the nearest triangle on or
  // beyond the bound.
  const auto& f = grid_[grid_cell(i[0], i[1], i[2])];
  const double rounding =
      1e-15 * (p.cwiseAbs().maxCoeff() + center_.cwiseAbs().maxCoeff()) + 1e-12 * radius_;
  return ((p - center_) - Vec3(f[0], f[1], f[2])).norm() * (1 + 1e-9) + grid_slack_ + rounding;
}

void MeshQuery::compute_normals() {
  const TriangleMesh& m = *mesh_;
  const auto n = static_cast<int>(m.triangles.size());
  const std::size_t nv = m.vertices.size();

  // Pseudo-normals: the face normal; per edge the sum of the two faces' normals (both weighted
  // by the angle π); per vertex the sum of the faces' normals weighted by their angle there.
  reserve_huge(face_normal_, m.triangles.size());
  face_normal_.resize(m.triangles.size());
  reserve_huge(edge_normal_, m.triangles.size());
  edge_normal_.resize(m.triangles.size());
  reserve_huge(vertex_normal_, nv);
  vertex_normal_.assign(nv, Vec3::Zero());
  for (int t = 0; t < n; ++t) {
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    const Vec3 &a = corner(m, tri, 0), &b = corner(m, tri, 1), &c = corner(m, tri, 2);
    const Vec3 fn = (b - a).cross(c - a).normalized();
    face_normal_[static_cast<std::size_t>(t)] = fn;
    vertex_normal_[static_cast<std::size_t>(tri[0])] += corner_angle(a, b, c) * fn;
    vertex_normal_[static_cast<std::size_t>(tri[1])] += corner_angle(b, c, a) * fn;
    vertex_normal_[static_cast<std::size_t>(tri[2])] += corner_angle(c, a, b) * fn;
  }
  for (Vec3& v : vertex_normal_) {
    if (v.squaredNorm() > 0) v.normalize();
  }
  // The triangles around each edge, found through the edges leaving each vertex: an edge
  // {i, j} is every i -> j and every j -> i.
  const OutgoingEdges out = outgoing_edges(m);
  if (m.closed) find_vertex_fans(out);
  auto add_edges = [&](int from, int to, Vec3& sum) {
    const auto [first, last] = out.between(from, to);
    for (int h = first; h < last; ++h)
      sum += face_normal_[static_cast<std::size_t>(out.tri[static_cast<std::size_t>(h)])];
  };
  for (int t = 0; t < n; ++t) {
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    for (std::size_t k = 0; k < 3; ++k) {
      const int i = tri[k], j = tri[(k + 1) % 3];
      Vec3 s = Vec3::Zero();
      add_edges(std::min(i, j), std::max(i, j), s);
      add_edges(std::max(i, j), std::min(i, j), s);
      // Folded-over faces of an open mesh can cancel; the face's own normal is then as good.
      edge_normal_[static_cast<std::size_t>(t)][k] =
          s.squaredNorm() > 1e-24 ? Vec3(s.normalized())
                                  : face_normal_[static_cast<std::size_t>(t)];
    }
  }
}

// A closed mesh's vertex where parts meet at a point only (two cubes corner to corner) has its
// triangles in more than one fan (triangles joined around it by shared edges); the fans'
// normals can cancel in the vertex's sum. Such a vertex keeps each fan's angle-weighted normal.
void MeshQuery::find_vertex_fans(const OutgoingEdges& out) {
  const TriangleMesh& m = *mesh_;
  auto corner_of = [](const std::array<int, 3>& tri, int v) {
    return tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
  };
  std::vector<int> parent, fan;
  for (std::size_t v = 0; v + 1 < out.start.size(); ++v) {
    const int first = out.start[v], degree = out.start[v + 1] - first;
    if (degree < 6) continue;  // two fans need three triangles each
    parent.resize(static_cast<std::size_t>(degree));
    for (int i = 0; i < degree; ++i) parent[static_cast<std::size_t>(i)] = i;
    auto root = [&](int i) {
      while (parent[static_cast<std::size_t>(i)] != i) {
        i = parent[static_cast<std::size_t>(i)] =
            parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      }
      return i;
    };
    // The triangle of each edge v -> w is joined to the one of w -> v, whose own edge leaving v
    // runs to the corner after v in it.
    for (int i = 0; i < degree; ++i) {
      const int w = out.end[static_cast<std::size_t>(first + i)];
      const auto [rf, rl] = out.between(w, static_cast<int>(v));
      for (int r = rf; r < rl; ++r) {
        const int t = out.tri[static_cast<std::size_t>(r)];
        const auto& tri = m.triangles[static_cast<std::size_t>(t)];
        const auto [hf, hl] = out.between(
            static_cast<int>(v),
            tri[static_cast<std::size_t>((corner_of(tri, static_cast<int>(v)) + 1) % 3)]);
        for (int h = hf; h < hl; ++h) {
          if (out.tri[static_cast<std::size_t>(h)] == t)
            parent[static_cast<std::size_t>(root(i))] = root(h - first);
        }
      }
    }
    fan.assign(static_cast<std::size_t>(degree), -1);
    std::vector<Vec3> normals;
    for (int i = 0; i < degree; ++i) {
      const int r = root(i);
      if (fan[static_cast<std::size_t>(r)] < 0) {
        fan[static_cast<std::size_t>(r)] = static_cast<int>(normals.size());
        normals.push_back(Vec3::Zero());
      }
      const auto t = static_cast<std::size_t>(out.tri[static_cast<std::size_t>(first + i)]);
      const auto& tri = m.triangles[t];
      const int k = corner_of(tri, static_cast<int>(v));
      normals[static_cast<std::size_t>(fan[static_cast<std::size_t>(r)])] +=
          corner_angle(corner(m, tri, k), corner(m, tri, (k + 1) % 3),
                       corner(m, tri, (k + 2) % 3)) *
          face_normal_[t];
    }
    if (normals.size() < 2) continue;
    for (Vec3& n : normals) n.normalize();
    fan_normals_.emplace(static_cast<int>(v), std::move(normals));
  }
}

void MeshQuery::build_tree() {
  const TriangleMesh& m = *mesh_;
  const auto n = static_cast<int>(m.triangles.size());

  // The bounds of every corner, and a sphere around them.
  for (const auto& tri : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      bounds_.lo = bounds_.lo.cwiseMin(corner(m, tri, k));
      bounds_.hi = bounds_.hi.cwiseMax(corner(m, tri, k));
    }
  }
  center_ = 0.5 * (bounds_.lo + bounds_.hi);
  offset_slack_ = std::ldexp(center_.lpNorm<1>(), -26);
  for (const auto& tri : m.triangles) {
    for (int k = 0; k < 3; ++k) radius_ = std::max(radius_, (corner(m, tri, k) - center_).norm());
  }
  // The float boxes' unit: the radius comes out in [1, 2).
  box_scale_ = radius_ > 0 && std::isfinite(radius_) ? std::ldexp(1.0, -std::ilogb(radius_)) : 1.0;
  box_scale2_ = box_scale_ * box_scale_;

  // The tree, over the triangles' boxes relative to the centre.
  std::vector<BuildItem> items;
  reserve_huge(items, m.triangles.size());
  items.resize(m.triangles.size());
  for (int t = 0; t < n; ++t) {
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    const Vec3 a = (corner(m, tri, 0) - center_) * box_scale_,
               b = (corner(m, tri, 1) - center_) * box_scale_,
               c = (corner(m, tri, 2) - center_) * box_scale_;
    const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    BuildItem& it = items[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) {
      it.box.lo[k] = round_down(lo[k]);
      it.box.hi[k] = round_up(hi[k]);
      it.c[k] = 0.5f * (it.box.lo[k] + it.box.hi[k]);
    }
    it.triangle = t;
  }
  reserve_huge(nodes_, m.triangles.size() / 2 + 1);
  Range whole{0, n, 0, {}, {}};
  range_bounds(items, 0, n, whole.box, whole.cbox);
  if (m.triangles.size() < kParallelTriangles) {
    build(nodes_, depth_, items, whole, 0);
  } else {
    // The root's pieces cover disjoint ranges of the items: the later ones, about half the
    // triangles, are built on a second thread into a node array of their own, appended after.
    nodes_.emplace_back();
    Range parts[4];
    const int nr = split_node(items, whole, parts);
    int split = nr, in_first = 0;
    for (int i = 0; i < nr && 2 * (in_first + parts[i].count) <= n; ++i)
      in_first += parts[i].count, split = i + 1;
    split = std::clamp(split, 1, nr);
    int child[4] = {0, 0, 0, 0};
    // Index 0 stays unused, so that a node of the second array never has the code 0.
    std::vector<Node> later(1);
    reserve_huge(later, static_cast<std::size_t>(n - in_first) / 2 + 2);
    int later_levels = 0;
    auto build_later = [&] {
      for (int i = split; i < nr; ++i) {
        child[i] =
            parts[i].count == 1 ? ~parts[i].first : build(later, later_levels, items, parts[i], 1);
      }
    };
    std::future<void> second;
    try {
      second = std::async(std::launch::async, build_later);
    } catch (const std::system_error&) {
      build_later();
    }
    for (int i = 0; i < split; ++i) {
      child[i] = parts[i].count == 1 ? ~parts[i].first : build(nodes_, depth_, items, parts[i], 1);
    }
    if (second.valid()) second.get();
    const int offset = static_cast<int>(nodes_.size()) - 1;
    for (int i = split; i < nr; ++i) {
      if (child[i] >= 0) child[i] += offset;
    }
    for (auto it = later.begin() + 1; it != later.end(); ++it) {
      for (int& c : it->child) {
        if (c > 0) c += offset;
      }
      nodes_.push_back(*it);
    }
    depth_ = std::max(depth_, later_levels);
    fill(nodes_[0], parts, nr, child);
  }

  reserve_huge(tris_, m.triangles.size());
  reserve_huge(slot_of_, m.triangles.size());
  tris_.resize(m.triangles.size());
  slot_of_.resize(m.triangles.size());
  for (int s = 0; s < n; ++s) {
    const int t = items[static_cast<std::size_t>(s)].triangle;
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    tris_[static_cast<std::size_t>(s)] = {
        corner(m, tri, 0), corner(m, tri, 1), corner(m, tri, 2), t,
        is_sliver(corner(m, tri, 0), corner(m, tri, 1), corner(m, tri, 2))};
    slot_of_[static_cast<std::size_t>(t)] = s;
  }
}

namespace {
// The columns of m made exactly orthonormal (to double rounding; the bound's factor assumes
// it): the first kept, the last made perpendicular to it, the middle one their cross product.
// The 3x3 eigensolver's vectors can be far from orthogonal when eigenvalues nearly repeat;
// any orthonormal axes give a valid bound, only a less tight one. A degenerate or non-finite
// m gives the coordinate axes.
math::Mat3 orthonormal(const math::Mat3& m) {
  if (!m.allFinite() || m.col(0).norm() == 0) return math::Mat3::Identity();
  const Vec3 w = m.col(0).normalized();
  Vec3 u = m.col(2) - m.col(2).dot(w) * w;
  if (!(u.norm() > 1e-6)) u = w.unitOrthogonal();
  u.normalize();
  math::Mat3 out;
  out << w, u.cross(w), u;
  return out;
}
}  // namespace

// Each child's oriented box, bottom up. A triangle's axes are its own (an edge, the normal
// and the third between them), so that its box is the flat rectangle around it. A node's axes
// are the eigenvectors of the covariance of its triangles' corners (the thinnest along the
// patch's normal), from moments summed up the tree, and its intervals those of its corners'
// projections. (Bounding a node's interval by its children's boxes instead thickens a curved
// patch's box by its children's sag at each level: 10-15% slower queries, and the build was
// no faster, its time being mostly the first touch of the arrays.)
void MeshQuery::fit_oriented_boxes() {
  // Sums over a part's corners, relative to the centre, and its slots [first, last).
  struct Moments {
    int first = std::numeric_limits<int>::max(), last = -1;
    Vec3 sum = Vec3::Zero();
    math::Mat3 second = math::Mat3::Zero();
  };
  const std::size_t nn = nodes_.size();
  std::vector<Moments> moments(nn);
  reserve_huge(oriented_, nn);
  oriented_.resize(nn);
  // Rounding in the projections, here and in the query's double path, is a few units of 1e-16
  // of the distance from the centre; this padding covers it.
  const double pad = 1e-12 * radius_ * box_scale_;

  auto fit_node = [&](std::size_t n) {
    const Node& node = nodes_[n];
    Oriented& o = oriented_[n];
    Moments& total = moments[n];
    for (int i = 0; i < 4; ++i) {
      const int code = node.child[i];
      if (!(node.lo[0][i] <= node.hi[0][i])) {
        // Unused: empty, infinitely far, like the axis-aligned box.
        for (int k = 0; k < 3; ++k) {
          for (int j = 0; j < 3; ++j) o.axis[k][j][i] = 0;
          o.lo[k][i] = std::numeric_limits<float>::infinity();
          o.hi[k][i] = -std::numeric_limits<float>::infinity();
        }
        continue;
      }
      math::Mat3 axes;
      int first, last;
      if (code < 0) {
        const Tri& t = tris_[static_cast<std::size_t>(~code)];
        for (const Vec3* v : {&t.a, &t.b, &t.c}) {
          const Vec3 x = (*v - center_) * box_scale_;
          total.sum += x;
          total.second.noalias() += x * x.transpose();
        }
        const Vec3 u = (t.b - t.a).normalized(), nrm = (t.b - t.a).cross(t.c - t.a).normalized();
        axes << u, nrm.cross(u), nrm;
        first = ~code, last = ~code + 1;
      } else {
        const Moments& m = moments[static_cast<std::size_t>(code)];
        total.sum += m.sum;
        total.second += m.second;
        const double count = 3.0 * (m.last - m.first);
        const Vec3 mean = m.sum / count;
        Eigen::SelfAdjointEigenSolver<math::Mat3> eig;
        eig.computeDirect(m.second / count - mean * mean.transpose());
        axes = eig.eigenvectors();
        first = m.first, last = m.last;
      }
      total.first = std::min(total.first, first), total.last = std::max(total.last, last);
      axes = orthonormal(axes);
      // The axes as the query reads them, in float; the intervals are taken along those.
      math::Mat3 a;
      for (int k = 0; k < 3; ++k) {
        for (int j = 0; j < 3; ++j) {
          o.axis[k][j][i] = static_cast<float>(axes(j, k));
          a(k, j) = o.axis[k][j][i];
        }
      }
      Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
      for (int s = first; s < last; ++s) {
        const Tri& t = tris_[static_cast<std::size_t>(s)];
        for (const Vec3* v : {&t.a, &t.b, &t.c}) {
          const Vec3 pr = a * ((*v - center_) * box_scale_);
          lo = lo.cwiseMin(pr), hi = hi.cwiseMax(pr);
        }
      }
      for (int k = 0; k < 3; ++k) {
        o.lo[k][i] = round_down(lo[k] - pad), o.hi[k][i] = round_up(hi[k] + pad);
      }
    }
  };
  // The nodes come after their parents and each subtree is a run of consecutive indices, so
  // a pass from the back meets every child before its parent. A large mesh's root children's
  // subtrees (about half the nodes) are fitted on a second thread.
  std::size_t cut = 1;
  std::future<void> later;
  if (tris_.size() >= kParallelTriangles && nn > 1) {
    std::vector<std::size_t> starts;
    for (int code : nodes_[0].child) {
      if (code > 0) starts.push_back(static_cast<std::size_t>(code));
    }
    std::sort(starts.begin(), starts.end());
    if (starts.size() >= 2) {
      cut = starts[starts.size() / 2];
      try {
        later = std::async(std::launch::async, [&, cut] {
          for (std::size_t n = nn; n-- > cut;) fit_node(n);
        });
      } catch (const std::system_error&) {
        cut = 1;
      }
    }
  }
  if (!later.valid()) cut = nn;
  for (std::size_t n = cut; n-- > 1;) fit_node(n);
  if (later.valid()) later.get();
  if (nn > 0) fit_node(0);
}

// A node's part split, largest piece first, until there are four pieces or every piece is one
// triangle: the tree is as shallow and its nodes as full as the splits allow. Returns how many
// pieces, in memory order, so that a node's triangles are neighbours in tris_.
int MeshQuery::split_node(std::vector<BuildItem>& items, const Range& whole, Range* parts) {
  int nr = 1;
  parts[0] = whole;
  while (nr < 4) {
    int widest = -1;
    for (int i = 0; i < nr; ++i) {
      if (parts[i].count > 1 && (widest < 0 || parts[i].count > parts[widest].count)) widest = i;
    }
    if (widest < 0) break;
    const Range r = parts[widest];
    const Split sp =
        split_range<BuildItem, Split, Box>(items, r.first, r.count, r.cbox, r.depth >= kSahDepth);
    parts[widest] = {r.first, sp.left, r.depth + 1, sp.box[0], sp.cbox[0]};
    parts[nr++] = {r.first + sp.left, r.count - sp.left, r.depth + 1, sp.box[1], sp.cbox[1]};
  }
  std::sort(parts, parts + nr, [](const Range& x, const Range& y) { return x.first < y.first; });
  return nr;
}

// A node's children from its `count` pieces and their codes; an unused slot gets an empty box,
// which is infinitely far, and the code 0.
void MeshQuery::fill(Node& node, const Range* parts, int count, const int* child) {
  for (int i = 0; i < 4; ++i) {
    const Box b = i < count ? parts[i].box : Box{};
    for (int k = 0; k < 3; ++k) node.lo[k][i] = b.lo[k], node.hi[k][i] = b.hi[k];
    node.child[i] = i < count ? child[i] : 0;
    node.leaf[i] = i < count && parts[i].count > 1 && parts[i].count <= 4 ? parts[i].first : -1;
  }
}

// A node over `range`, appended to `nodes` before its descendants: its (up to) four pieces are
// its children; a piece of one triangle is that triangle's slot, a larger one a node built the
// same way. `levels` keeps the deepest level reached.
int MeshQuery::build(std::vector<Node>& nodes, int& levels, std::vector<BuildItem>& items,
                     const Range& range, int level) {
  const int index = static_cast<int>(nodes.size());
  nodes.emplace_back();
  levels = std::max(levels, level);
  if (levels > kMaxLevels) throw std::logic_error("MeshQuery: the tree is deeper than its stack");
  Range parts[4];
  const int nr = split_node(items, range, parts);
  int child[4] = {0, 0, 0, 0};
  for (int i = 0; i < nr; ++i) {
    child[i] =
        parts[i].count == 1 ? ~parts[i].first : build(nodes, levels, items, parts[i], level + 1);
  }
  fill(nodes[static_cast<std::size_t>(index)], parts, nr, child);
  return index;
}

NearestPoint MeshQuery::finish(const Vec3& p, int slot, const TrianglePoint& tp) const {
  const int t = tris_[static_cast<std::size_t>(slot)].triangle;
  NearestPoint r;
  r.point = tp.point;
  r.triangle = t;
  const Vec3 diff = p - tp.point;
  const double d = diff.norm();
  const auto ti = static_cast<std::size_t>(t);
  if (mesh_->closed) {
    Vec3 pseudo = face_normal_[ti];
    if (tp.feature == Feature::kEdge) {
      pseudo = edge_normal_[ti][static_cast<std::size_t>(tp.index)];
    } else if (tp.feature == Feature::kVertex) {
      pseudo = vertex_normal_[static_cast<std::size_t>(
          mesh_->triangles[ti][static_cast<std::size_t>(tp.index)])];
    }
    // Where parts meet at this vertex only, p is inside when inside any of them.
    bool inward = diff.dot(pseudo) < 0;
    if (tp.feature == Feature::kVertex && !fan_normals_.empty()) {
      const auto fans = fan_normals_.find(mesh_->triangles[ti][static_cast<std::size_t>(tp.index)]);
      if (fans != fan_normals_.end()) {
        pseudo = fans->second.front();
        inward = std::any_of(fans->second.begin(), fans->second.end(),
                             [&](const Vec3& f) { return diff.dot(f) < 0; });
      }
    }
    // Beyond the bounding sphere a point is outside whatever the rounding: there, squared
    // distances of 1e33 and more cannot tell a near face from a far one, and a far face's
    // pseudo-normal would say inside.
    const bool inside = inward && (p - center_).squaredNorm() <= radius_ * radius_;
    r.distance = inside ? -d : d;
    r.normal = d > 0 ? Vec3((inside ? -1.0 : 1.0) / d * diff) : pseudo;
  } else {
    r.distance = d;
    r.normal = d > 0 ? Vec3(diff / d) : face_normal_[ti];
  }
  return r;
}

std::size_t MeshQuery::fan_bytes() const {
  std::size_t bytes = 0;
  for (const auto& [v, normals] : fan_normals_) bytes += sizeof(v) + normals.size() * sizeof(Vec3);
  return bytes;
}

std::size_t MeshQuery::memory_bytes() const {
  return nodes_.size() * sizeof(Node) + oriented_.size() * sizeof(Oriented) +
         tris_.size() * sizeof(Tri) + slot_of_.size() * sizeof(int) +
         face_normal_.size() * sizeof(Vec3) + edge_normal_.size() * sizeof(edge_normal_[0]) +
         vertex_normal_.size() * sizeof(Vec3) + fan_bytes() + grid_.size() * sizeof(grid_[0]);
}

NearestPoint MeshQuery::nearest(const Vec3& p) const { return nearest(p, -1); }

NearestPoint MeshQuery::nearest(const Vec3& p, int hint_triangle) const {
  double best2 = kInf;
  double box_best2 = kInf;  // best2 in the boxes' units
  int best_slot = -1;
  TrianglePoint best;
  auto try_slot = [&](int s) {
    const Tri& tri = tris_[static_cast<std::size_t>(s)];
    const TrianglePoint tp = tri.sliver ? closest_point_by_candidates(p, tri.a, tri.b, tri.c)
                                        : closest_point_by_regions(p, tri.a, tri.b, tri.c);
    const double d2 = (p - tp.point).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      box_best2 = d2 * box_scale2_;
      best_slot = s;
      best = tp;
      // What finish() reads for the sign, which is most often this triangle's.
      const auto t = static_cast<std::size_t>(tri.triangle);
      prefetch(&face_normal_[t], 1);
      prefetch(&edge_normal_[t], 2);
      prefetch(&mesh_->triangles[t], 1);
    }
  };
  if (hint_triangle >= 0 && static_cast<std::size_t>(hint_triangle) < slot_of_.size()) {
    try_slot(slot_of_[static_cast<std::size_t>(hint_triangle)]);
  } else {
    const double u = distance_bound(p);
    best2 = u * u;
    box_best2 = best2 * box_scale2_;
  }
  auto walk = [&] {
    // Depth first, nearest child first: the first triangles reached give a tight bound that
    // prunes most of the tree. Each entry keeps its box distance so stale entries are skipped
    // cheaply. The boxes are relative to the centre, in box_scale_ units; so is q.
    struct Entry {
      int code;
      double d2;
    };
    Entry stack[kStackSize];
    int top = 0;
    stack[top++] = {0, 0.0};
    const Vec3 q = (p - center_) * box_scale_;
    const QueryPoint fq(q, (2 * radius_ + offset_slack_) * box_scale_);
    while (top > 0) {
      const Entry e = stack[--top];
      if (e.d2 >= box_best2) continue;
      if (e.code < 0) {
        try_slot(~e.code);
        continue;
      }
      const Node& node = nodes_[static_cast<std::size_t>(e.code)];
      const Oriented& o = oriented_[static_cast<std::size_t>(e.code)];
      // Lower bounds on the squared distances from q to the four children (infinite for an unused
      // slot), in double from the float boxes, which convert exactly; and which of them are
      // nearer than the best.
      double d2[4];
      const unsigned live = child_distances2(node, o, fq, box_best2, d2);
      if (live == 0) continue;
      // Those children, pushed farthest first (an insertion sort of at most four, in place on
      // the stack) so that the nearest is popped next.
      const int base = top;
      for (int i = 0; i < 4; ++i) {
        if (!(live & (1U << i))) continue;
        const int code = node.child[i];
        // Fetched now, while the nearer children are worked on: the walk is bound by memory.
        if (code < 0) {
          prefetch(&tris_[static_cast<std::size_t>(~code)]);
        } else {
          prefetch(&nodes_[static_cast<std::size_t>(code)], sizeof(Node) / 64);
          prefetch(&oriented_[static_cast<std::size_t>(code)], sizeof(Oriented) / 64);
          if (node.leaf[i] >= 0) {
            // Up to four triangles, up to the end of the array: the lines they span.
            const auto first = static_cast<std::size_t>(node.leaf[i]);
            const std::size_t bytes = std::min<std::size_t>(4, tris_.size() - first) * sizeof(Tri);
            const std::size_t skew = reinterpret_cast<std::uintptr_t>(&tris_[first]) % 64;
            prefetch(&tris_[first], static_cast<int>((skew + bytes + 63) / 64));
          }
        }
        int j = top++;
        for (; j > base && stack[j - 1].d2 < d2[i]; --j) stack[j] = stack[j - 1];
        stack[j] = {code, d2[i]};
      }
    }
  };
  walk();
  // Should rounding ever have made the grid's bound too tight to admit any triangle, the walk
  // is repeated without it: the answer never depends on the grid.
  if (best_slot < 0) {
    best2 = box_best2 = kInf;
    walk();
  }
  return finish(p, best_slot, best);
}

MeshQuery::SegmentNearest MeshQuery::nearest_to_segment(const Vec3& p0, const Vec3& p1,
                                                        int hint_triangle) const {
  double best2 = kInf;
  double box_best2 = kInf;  // best2 in the boxes' units
  int best_slot = -1;
  SegmentTrianglePoint best;
  auto try_slot = [&](int s) {
    const Tri& tri = tris_[static_cast<std::size_t>(s)];
    const SegmentTrianglePoint sp = closest_segment_triangle(p0, p1, tri.a, tri.b, tri.c);
    if (sp.distance2 < best2)
      best2 = sp.distance2, box_best2 = best2 * box_scale2_, best_slot = s, best = sp;
  };
  if (hint_triangle >= 0 && static_cast<std::size_t>(hint_triangle) < slot_of_.size()) {
    try_slot(slot_of_[static_cast<std::size_t>(hint_triangle)]);
  } else {
    const double u = std::min(distance_bound(p0), distance_bound(p1));
    best2 = u * u;
    box_best2 = best2 * box_scale2_;
  }
  // The boxes are relative to the centre, in box_scale_ units, in float rounded outwards; so
  // are the segment's ends here, in double. Their rounding, and the box distance's, are far
  // below this margin, taken off each box distance so that it stays a lower bound.
  const Vec3 q0 = (p0 - center_) * box_scale_, q1 = (p1 - center_) * box_scale_;
  const double margin = (1e-12 * (radius_ + (p0 - center_).norm() + (p1 - center_).norm()) +
                         std::ldexp(center_.lpNorm<1>(), -50)) *
                        box_scale_;
  const Vec3 seg_lo = q0.cwiseMin(q1), seg_hi = q0.cwiseMax(q1);
  auto walk = [&] {
    struct Entry {
      int code;
      double d2;
    };
    Entry stack[kStackSize];
    int top = 0;
    stack[top++] = {0, 0.0};
    while (top > 0) {
      const Entry e = stack[--top];
      if (e.d2 >= box_best2) continue;
      if (e.code < 0) {
        try_slot(~e.code);
        continue;
      }
      const Node& node = nodes_[static_cast<std::size_t>(e.code)];
      const Oriented& o = oriented_[static_cast<std::size_t>(e.code)];
      const int base = top;
      for (int i = 0; i < 4; ++i) {
        const Vec3 lo(node.lo[0][i], node.lo[1][i], node.lo[2][i]),
            hi(node.hi[0][i], node.hi[1][i], node.hi[2][i]);
        if (!(lo.x() <= hi.x())) continue;  // an unused slot
        // The gap between the box and the segment's box first: cheap, and it settles most.
        const Vec3 gap = (lo - seg_hi).cwiseMax(seg_lo - hi).cwiseMax(0.0);
        const double coarse = std::max(0.0, gap.norm() - margin);
        if (coarse * coarse >= box_best2) continue;
        double d = std::max(0.0, std::sqrt(segment_box_distance2(q0, q1, lo, hi)) - margin);
        if (d * d >= box_best2) continue;
        // The oriented box, in its own axes: far tighter beside a curved patch. The float axes
        // are orthonormal to about 1e-7, so distances along them are shrunk by 1e-6.
        math::Mat3 axes;
        for (int k = 0; k < 3; ++k) {
          for (int j = 0; j < 3; ++j) axes(k, j) = o.axis[k][j][i];
        }
        const Vec3 olo(o.lo[0][i], o.lo[1][i], o.lo[2][i]), ohi(o.hi[0][i], o.hi[1][i], o.hi[2][i]);
        const double od =
            std::sqrt(segment_box_distance2(axes * q0, axes * q1, olo, ohi)) * (1 - 1e-6) - margin;
        d = std::max(d, od);
        if (d * d >= box_best2) continue;
        int j = top++;
        for (; j > base && stack[j - 1].d2 < d * d; --j) stack[j] = stack[j - 1];
        stack[j] = {node.child[i], d * d};
      }
    }
  };
  walk();
  if (best_slot < 0) {  // the grid's bound was too tight for rounding: as in nearest()
    best2 = box_best2 = kInf;
    walk();
  }
  SegmentNearest r;
  r.s = best.s;
  r.surface = finish(p0 + best.s * (p1 - p0), best_slot, best.on_triangle);
  return r;
}

}  // namespace snookie::mesh
