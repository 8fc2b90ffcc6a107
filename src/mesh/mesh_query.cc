#include "mesh/mesh_query.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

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

// Squared distances from q to a node's four child boxes into d2, and a bit mask of those
// below `bound`. Branch-free, two boxes per SSE2 instruction where available.
template <typename Node>
unsigned box_distances2(const Node& node, const Vec3& q, double bound, double* d2) {
#if defined(__SSE2__)
  unsigned live = 0;
  const __m128d zero = _mm_setzero_pd(), limit = _mm_set1_pd(bound);
  __m128 lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = _mm_load_ps(node.lo[k]), hi[k] = _mm_load_ps(node.hi[k]);
  for (int half = 0; half < 2; ++half) {
    __m128d sum = zero;
    for (int k = 0; k < 3; ++k) {
      const __m128 l = half == 0 ? lo[k] : _mm_movehl_ps(lo[k], lo[k]);
      const __m128 h = half == 0 ? hi[k] : _mm_movehl_ps(hi[k], hi[k]);
      const __m128d qk = _mm_set1_pd(q[k]);
      const __m128d d = _mm_max_pd(_mm_max_pd(_mm_sub_pd(_mm_cvtps_pd(l), qk), _mm_sub_pd(qk, _mm_cvtps_pd(h))), zero);
      sum = _mm_add_pd(sum, _mm_mul_pd(d, d));
    }
    _mm_storeu_pd(d2 + 2 * half, sum);
    live |= static_cast<unsigned>(_mm_movemask_pd(_mm_cmplt_pd(sum, limit))) << (2 * half);
  }
  return live;
#else
  unsigned live = 0;
  for (int i = 0; i < 4; ++i) {
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::max(std::max(node.lo[k][i] - q[k], q[k] - node.hi[k][i]), 0.0);
      sum += d * d;
    }
    d2[i] = sum;
    if (sum < bound) live |= 1U << i;
  }
  return live;
#endif
}

// Both cache lines of a node or a triangle.
void prefetch(const void* p) {
#if defined(__SSE2__)
  _mm_prefetch(static_cast<const char*>(p), _MM_HINT_T0);
  _mm_prefetch(static_cast<const char*>(p) + 64, _MM_HINT_T0);
#else
  (void)p;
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

TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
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

struct MeshQuery::BuildItem {
  Box box;       // the triangle's, relative to center_
  float c[3];    // the box's centre, which the splits sort by
  int triangle;
};

// One binary split of a range: how many items went left, and each side's box and box of
// centres.
struct MeshQuery::Split {
  int left = 0;
  Box box[2], cbox[2];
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
  if (median || !(extent > 0)) {
    out.left = count / 2;
    if (extent > 0) {
      std::nth_element(begin, begin + out.left, end,
                       [axis](const Item& x, const Item& y) { return x.c[axis] < y.c[axis]; });
    }
  } else {
    const float lo = cbox.lo[axis], scale = kBins / extent;
    auto bin_of = [&](const Item& it) {
      return std::min(kBins - 1, static_cast<int>((it.c[axis] - lo) * scale));
    };
    int n[kBins] = {};
    Box b[kBins], cb[kBins];
    for (auto it = begin; it != end; ++it) {
      const int k = bin_of(*it);
      ++n[k];
      b[k].grow(it->box);
      cb[k].grow(it->c);
    }
    // Sweeps from both ends: the cost of a plane before bin k is A(left)·N(left) + A(right)·N(right).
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
    // The lowest and highest centres fall in the first and last bins, so a plane exists.
    out.left = static_cast<int>(std::partition(begin, end, [&](const Item& it) { return bin_of(it) < best; }) - begin);
    for (int k = 0; k < kBins; ++k) {
      out.box[k < best ? 0 : 1].grow(b[k]);
      out.cbox[k < best ? 0 : 1].grow(cb[k]);
    }
    return out;
  }
  range_bounds(items, first, out.left, out.box[0], out.cbox[0]);
  range_bounds(items, first + out.left, count - out.left, out.box[1], out.cbox[1]);
  return out;
}

}  // namespace

MeshQuery::MeshQuery(std::shared_ptr<const TriangleMesh> mesh) : mesh_(std::move(mesh)) {
  const TriangleMesh& m = *mesh_;
  const auto n = static_cast<int>(m.triangles.size());
  const std::size_t nv = m.vertices.size();

  // Pseudo-normals: the face normal; per edge the sum of the two faces' normals (both weighted
  // by the angle π); per vertex the sum of the faces' normals weighted by their angle there.
  face_normal_.resize(m.triangles.size());
  edge_normal_.resize(m.triangles.size());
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
  // The triangles around each edge, found through the edges leaving each vertex (a compressed
  // table, vertex -> its outgoing edges' far ends and triangles) rather than a hash map: an
  // edge {i, j} is every i -> j and every j -> i.
  std::vector<int> out_start(nv + 1, 0);
  for (const auto& tri : m.triangles) {
    for (const int v : tri) ++out_start[static_cast<std::size_t>(v) + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) out_start[v + 1] += out_start[v];
  std::vector<int> out_end(3 * m.triangles.size()), out_tri(3 * m.triangles.size());
  {
    std::vector<int> fill(out_start.begin(), out_start.end() - 1);
    for (int t = 0; t < n; ++t) {
      const auto& tri = m.triangles[static_cast<std::size_t>(t)];
      for (std::size_t k = 0; k < 3; ++k) {
        const auto h = static_cast<std::size_t>(fill[static_cast<std::size_t>(tri[k])]++);
        out_end[h] = tri[(k + 1) % 3];
        out_tri[h] = t;
      }
    }
  }
  auto add_edges = [&](int from, int to, Vec3& sum) {
    for (int h = out_start[static_cast<std::size_t>(from)]; h < out_start[static_cast<std::size_t>(from) + 1]; ++h) {
      if (out_end[static_cast<std::size_t>(h)] == to) sum += face_normal_[static_cast<std::size_t>(out_tri[static_cast<std::size_t>(h)])];
    }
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
          s.squaredNorm() > 1e-24 ? Vec3(s.normalized()) : face_normal_[static_cast<std::size_t>(t)];
    }
  }

  // The bounds of every corner, and a sphere around them.
  for (const auto& tri : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      bounds_.lo = bounds_.lo.cwiseMin(corner(m, tri, k));
      bounds_.hi = bounds_.hi.cwiseMax(corner(m, tri, k));
    }
  }
  center_ = 0.5 * (bounds_.lo + bounds_.hi);
  for (const auto& tri : m.triangles) {
    for (int k = 0; k < 3; ++k) radius_ = std::max(radius_, (corner(m, tri, k) - center_).norm());
  }

  // The tree, over the triangles' boxes relative to the centre.
  std::vector<BuildItem> items(m.triangles.size());
  for (int t = 0; t < n; ++t) {
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    const Vec3 a = corner(m, tri, 0) - center_, b = corner(m, tri, 1) - center_, c = corner(m, tri, 2) - center_;
    const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    BuildItem& it = items[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) {
      it.box.lo[k] = round_down(lo[k]);
      it.box.hi[k] = round_up(hi[k]);
      it.c[k] = 0.5f * (it.box.lo[k] + it.box.hi[k]);
    }
    it.triangle = t;
  }
  nodes_.reserve(m.triangles.size() / 2 + 1);
  Box box, cbox;
  range_bounds(items, 0, n, box, cbox);
  build(items, 0, n, 0, 0, box, cbox);

  order_.resize(m.triangles.size());
  tris_.resize(m.triangles.size());
  slot_of_.resize(m.triangles.size());
  for (int s = 0; s < n; ++s) {
    const int t = items[static_cast<std::size_t>(s)].triangle;
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    order_[static_cast<std::size_t>(s)] = t;
    tris_[static_cast<std::size_t>(s)] = {corner(m, tri, 0), corner(m, tri, 1), corner(m, tri, 2)};
    slot_of_[static_cast<std::size_t>(t)] = s;
  }
}

// A node over items[first, first + count): two levels of binary splits give its (up to) four
// children; a child of one triangle is that triangle's slot, a larger one a node built the
// same way. `depth` counts binary splits above, for the median fallback.
int MeshQuery::build(std::vector<BuildItem>& items, int first, int count, int depth, int level,
                     const Box& box, const Box& cbox) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  depth_ = std::max(depth_, level);
  if (depth_ > kMaxLevels) throw std::logic_error("MeshQuery: the tree is deeper than its stack");
  struct Range {
    int first, count, depth;
    Box box, cbox;
  };
  // The node's range split, largest part first, until there are four parts or every part is
  // one triangle: the tree is as shallow and its nodes as full as the splits allow.
  Range ranges[4];
  int nr = 1;
  ranges[0] = {first, count, depth, box, cbox};
  while (nr < 4) {
    int widest = -1;
    for (int i = 0; i < nr; ++i) {
      if (ranges[i].count > 1 && (widest < 0 || ranges[i].count > ranges[widest].count)) widest = i;
    }
    if (widest < 0) break;
    const Range r = ranges[widest];
    const Split sp = split_range<BuildItem, Split, Box>(items, r.first, r.count, r.cbox, r.depth >= kSahDepth);
    ranges[widest] = {r.first, sp.left, r.depth + 1, sp.box[0], sp.cbox[0]};
    ranges[nr++] = {r.first + sp.left, r.count - sp.left, r.depth + 1, sp.box[1], sp.cbox[1]};
  }
  // In memory order, so that a node's triangles are neighbours in tris_.
  std::sort(ranges, ranges + nr, [](const Range& x, const Range& y) { return x.first < y.first; });
  int child[4] = {0, 0, 0, 0};
  for (int i = 0; i < nr; ++i) {
    child[i] = ranges[i].count == 1 ? ~ranges[i].first : build(items, ranges[i].first, ranges[i].count, ranges[i].depth, level + 1, ranges[i].box, ranges[i].cbox);
  }
  Node& node = nodes_[static_cast<std::size_t>(index)];
  for (int i = 0; i < 4; ++i) {
    const Box b = i < nr ? ranges[i].box : Box{};
    for (int k = 0; k < 3; ++k) node.lo[k][i] = b.lo[k], node.hi[k][i] = b.hi[k];
    node.child[i] = child[i];
  }
  return index;
}

NearestPoint MeshQuery::finish(const Vec3& p, int slot, const TrianglePoint& tp) const {
  const int t = order_[static_cast<std::size_t>(slot)];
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
      pseudo = vertex_normal_[static_cast<std::size_t>(mesh_->triangles[ti][static_cast<std::size_t>(tp.index)])];
    }
    const bool inside = diff.dot(pseudo) < 0;
    r.distance = inside ? -d : d;
    r.normal = d > 0 ? Vec3((inside ? -1.0 : 1.0) / d * diff) : pseudo;
  } else {
    r.distance = d;
    r.normal = d > 0 ? Vec3(diff / d) : face_normal_[ti];
  }
  return r;
}

NearestPoint MeshQuery::nearest(const Vec3& p) const { return nearest(p, -1); }

NearestPoint MeshQuery::nearest(const Vec3& p, int hint_triangle) const {
  double best2 = kInf;
  int best_slot = -1;
  TrianglePoint best;
  auto try_slot = [&](int s) {
    const Tri& tri = tris_[static_cast<std::size_t>(s)];
    const TrianglePoint tp = closest_point_on_triangle(p, tri.a, tri.b, tri.c);
    const double d2 = (p - tp.point).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best_slot = s;
      best = tp;
    }
  };
  if (hint_triangle >= 0 && static_cast<std::size_t>(hint_triangle) < slot_of_.size()) {
    try_slot(slot_of_[static_cast<std::size_t>(hint_triangle)]);
  }
  // Depth first, nearest child first: the first triangles reached give a tight bound that
  // prunes most of the tree. Each entry keeps its box distance so stale entries are skipped
  // cheaply. The boxes are relative to the centre; so is q.
  struct Entry {
    int code;
    double d2;
  };
  Entry stack[kStackSize];
  int top = 0;
  stack[top++] = {0, 0.0};
  const Vec3 q = p - center_;
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d2 >= best2) continue;
    if (e.code < 0) {
      try_slot(~e.code);
      continue;
    }
    const Node& node = nodes_[static_cast<std::size_t>(e.code)];
    // Squared distances from q to the four boxes (infinite for an unused slot), in double from
    // the float bounds, which convert exactly; and which of them are nearer than the best.
    double d2[4];
    const unsigned live = box_distances2(node, q, best2, d2);
    if (live == 0) continue;
    // Those children, pushed farthest first (an insertion sort of at most four, in place on
    // the stack) so that the nearest is popped next.
    const int base = top;
    for (int i = 0; i < 4; ++i) {
      if (!(live & (1U << i))) continue;
      const int code = node.child[i];
      // Fetched now, while the nearer children are worked on: the walk is bound by memory.
      prefetch(code >= 0 ? static_cast<const void*>(&nodes_[static_cast<std::size_t>(code)])
                         : static_cast<const void*>(&tris_[static_cast<std::size_t>(~code)]));
      int j = top++;
      for (; j > base && stack[j - 1].d2 < d2[i]; --j) stack[j] = stack[j - 1];
      stack[j] = {code, d2[i]};
    }
  }
  return finish(p, best_slot, best);
}

double winding_number(const TriangleMesh& mesh, const Vec3& p) {
  double omega = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = corner(mesh, t, 0) - p, b = corner(mesh, t, 1) - p, c = corner(mesh, t, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    // Van Oosterom and Strackee: tan(Ω/2) for the solid angle Ω the triangle subtends at p.
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    omega += 2 * std::atan2(num, den);
  }
  return omega / (4 * std::numbers::pi);
}

NearestPoint nearest_brute_force(const TriangleMesh& mesh, const Vec3& p) {
  double best2 = std::numeric_limits<double>::infinity();
  NearestPoint r;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Vec3 &a = corner(mesh, t, 0), &b = corner(mesh, t, 1), &c = corner(mesh, t, 2);
    const TrianglePoint tp = closest_point_on_triangle(p, a, b, c);
    const double d2 = (p - tp.point).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      r.point = tp.point;
      r.triangle = static_cast<int>(i);
    }
  }
  const Vec3 diff = p - r.point;
  const double d = diff.norm();
  const auto& t = mesh.triangles[static_cast<std::size_t>(r.triangle)];
  const Vec3 face = (corner(mesh, t, 1) - corner(mesh, t, 0)).cross(corner(mesh, t, 2) - corner(mesh, t, 0)).normalized();
  const bool inside = mesh.closed && winding_number(mesh, p) > 0.5;
  r.distance = inside ? -d : d;
  r.normal = d > 0 ? Vec3((inside ? -1.0 : 1.0) / d * diff) : face;
  return r;
}

}  // namespace snookie::mesh
