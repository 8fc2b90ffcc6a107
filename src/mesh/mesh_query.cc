#include "mesh/mesh_query.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

namespace snookie::mesh {
namespace {

using math::Vec3;

// Triangles per leaf: a few exact triangle tests are cheaper than another level of boxes.
constexpr int kLeafSize = 4;
// Deep enough for any tree a median split builds (depth <= log2 of the triangle count).
constexpr int kStackSize = 96;

double box_distance2(const Aabb& b, const Vec3& p) {
  const Vec3 d = (b.lo - p).cwiseMax(p - b.hi).cwiseMax(0.0);
  return d.squaredNorm();
}

void grow(Aabb& b, const Vec3& v) {
  b.lo = b.lo.cwiseMin(v);
  b.hi = b.hi.cwiseMax(v);
}

const Vec3& corner(const TriangleMesh& m, const std::array<int, 3>& t, int k) {
  return m.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
}

// The angle of the triangle at corner k [rad].
double corner_angle(const Vec3& at, const Vec3& u, const Vec3& v) {
  const Vec3 e1 = u - at, e2 = v - at;
  return std::atan2(e1.cross(e2).norm(), e1.dot(e2));
}

}  // namespace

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

MeshQuery::MeshQuery(std::shared_ptr<const TriangleMesh> mesh) : mesh_(std::move(mesh)) {
  const TriangleMesh& m = *mesh_;
  const auto n = static_cast<int>(m.triangles.size());

  // Pseudo-normals: the face normal; per edge the sum of the two faces' normals (both weighted
  // by the angle π); per vertex the sum of the faces' normals weighted by their angle there.
  face_normal_.resize(m.triangles.size());
  edge_normal_.resize(m.triangles.size());
  vertex_normal_.assign(m.vertices.size(), Vec3::Zero());
  std::unordered_map<std::uint64_t, Vec3> edge_sum;
  edge_sum.reserve(3 * m.triangles.size() / 2 + 1);
  auto edge_key = [](int i, int j) {
    const auto lo = static_cast<std::uint32_t>(std::min(i, j)), hi = static_cast<std::uint32_t>(std::max(i, j));
    return (static_cast<std::uint64_t>(lo) << 32) | hi;
  };
  for (int t = 0; t < n; ++t) {
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    const Vec3 &a = corner(m, tri, 0), &b = corner(m, tri, 1), &c = corner(m, tri, 2);
    const Vec3 fn = (b - a).cross(c - a).normalized();
    face_normal_[static_cast<std::size_t>(t)] = fn;
    vertex_normal_[static_cast<std::size_t>(tri[0])] += corner_angle(a, b, c) * fn;
    vertex_normal_[static_cast<std::size_t>(tri[1])] += corner_angle(b, c, a) * fn;
    vertex_normal_[static_cast<std::size_t>(tri[2])] += corner_angle(c, a, b) * fn;
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = edge_sum.try_emplace(edge_key(tri[static_cast<std::size_t>(k)], tri[static_cast<std::size_t>((k + 1) % 3)]), Vec3::Zero());
      it->second += fn;
    }
  }
  for (Vec3& v : vertex_normal_) {
    if (v.squaredNorm() > 0) v.normalize();
  }
  for (int t = 0; t < n; ++t) {
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) {
      const Vec3& s = edge_sum[edge_key(tri[static_cast<std::size_t>(k)], tri[static_cast<std::size_t>((k + 1) % 3)])];
      // Folded-over faces of an open mesh can cancel; the face's own normal is then as good.
      edge_normal_[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] =
          s.squaredNorm() > 1e-24 ? Vec3(s.normalized()) : face_normal_[static_cast<std::size_t>(t)];
    }
  }

  // The tree, over triangle centroids.
  std::vector<Vec3> centroids(m.triangles.size());
  order_.resize(m.triangles.size());
  for (int t = 0; t < n; ++t) {
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    centroids[static_cast<std::size_t>(t)] = (corner(m, tri, 0) + corner(m, tri, 1) + corner(m, tri, 2)) / 3;
    order_[static_cast<std::size_t>(t)] = t;
  }
  nodes_.reserve(2 * m.triangles.size() / kLeafSize + 2);
  build(0, n, centroids);
  tris_.resize(m.triangles.size());
  slot_of_.resize(m.triangles.size());
  for (int s = 0; s < n; ++s) {
    const auto& tri = m.triangles[static_cast<std::size_t>(order_[static_cast<std::size_t>(s)])];
    tris_[static_cast<std::size_t>(s)] = {corner(m, tri, 0), corner(m, tri, 1), corner(m, tri, 2)};
    slot_of_[static_cast<std::size_t>(order_[static_cast<std::size_t>(s)])] = s;
  }

  const Aabb& box = nodes_.front().box;
  center_ = 0.5 * (box.lo + box.hi);
  for (const auto& tri : m.triangles) {
    for (int k = 0; k < 3; ++k) radius_ = std::max(radius_, (corner(m, tri, k) - center_).norm());
  }
}

int MeshQuery::build(int first, int count, std::vector<Vec3>& centroids) {
  const TriangleMesh& m = *mesh_;
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Aabb box, cbox;
  for (int i = first; i < first + count; ++i) {
    const int t = order_[static_cast<std::size_t>(i)];
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    for (int k = 0; k < 3; ++k) grow(box, corner(m, tri, k));
    grow(cbox, centroids[static_cast<std::size_t>(t)]);
  }
  nodes_[static_cast<std::size_t>(index)].box = box;
  if (count <= kLeafSize) {
    nodes_[static_cast<std::size_t>(index)].first = first;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }
  // Median split along the centroids' longest extent: balanced, so the depth stays log2(n).
  int axis = 0;
  (cbox.hi - cbox.lo).maxCoeff(&axis);
  const int half = count / 2;
  auto begin = order_.begin() + first;
  std::nth_element(begin, begin + half, begin + count, [&](int x, int y) {
    return centroids[static_cast<std::size_t>(x)][axis] < centroids[static_cast<std::size_t>(y)][axis];
  });
  build(first, half, centroids);
  const int right = build(first + half, count - half, centroids);
  nodes_[static_cast<std::size_t>(index)].first = right;
  nodes_[static_cast<std::size_t>(index)].count = 0;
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
  double best2 = std::numeric_limits<double>::infinity();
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
  // Depth first, nearer child first: the first leaves reached give a tight bound that prunes
  // most of the tree. Each entry keeps its box distance so stale entries are skipped cheaply.
  struct Entry {
    int node;
    double d2;
  };
  Entry stack[kStackSize];
  int top = 0;
  stack[top++] = {0, box_distance2(nodes_[0].box, p)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d2 >= best2) continue;
    const Node& node = nodes_[static_cast<std::size_t>(e.node)];
    if (node.count > 0) {
      for (int s = node.first; s < node.first + node.count; ++s) try_slot(s);
      continue;
    }
    const int left = e.node + 1, right = node.first;
    const double dl = box_distance2(nodes_[static_cast<std::size_t>(left)].box, p);
    const double dr = box_distance2(nodes_[static_cast<std::size_t>(right)].box, p);
    const bool left_first = dl <= dr;
    const Entry near{left_first ? left : right, left_first ? dl : dr};
    const Entry far{left_first ? right : left, left_first ? dr : dl};
    if (far.d2 < best2) stack[top++] = far;
    if (near.d2 < best2) stack[top++] = near;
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
