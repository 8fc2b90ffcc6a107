#include "geometry/obstacle_index.h"

#include <algorithm>
#include <cmath>

namespace snookie::geometry {
namespace {

using math::Vec3;

constexpr int kLeafSize = 4;

// Distance from p to the segment a-b.
double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

// Distance from p to the box [lo, hi] (0 inside).
double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
}

}  // namespace

ObstacleIndex::ObstacleIndex(const std::vector<BoundingSphere>& bounds) : bounds_(bounds) {
  for (size_t i = 0; i < bounds_.size(); ++i) {
    if (std::isfinite(bounds_[i].radius)) {
      order_.push_back(static_cast<int>(i));
    } else {
      unbounded_.push_back(static_cast<int>(i));
    }
  }
  if (!order_.empty()) {
    nodes_.reserve(2 * order_.size() / kLeafSize + 2);
    build(0, static_cast<int>(order_.size()));
  }
}

int ObstacleIndex::build(int first, int count) {
  Node node;
  node.lo = Vec3::Constant(INFINITY);
  node.hi = Vec3::Constant(-INFINITY);
  for (int k = first; k < first + count; ++k) {
    const BoundingSphere& b = bounds_[static_cast<size_t>(order_[static_cast<size_t>(k)])];
    node.lo = node.lo.cwiseMin(b.center - Vec3::Constant(b.radius));
    node.hi = node.hi.cwiseMax(b.center + Vec3::Constant(b.radius));
  }
  const int at = static_cast<int>(nodes_.size());
  const Vec3 lo = node.lo, hi = node.hi;
  if (count <= kLeafSize) {
    node.first = first;
    node.count = count;
    nodes_.push_back(node);
    return at;
  }
  nodes_.push_back(node);
  // Split at the median centre along the box's longest side.
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const auto begin = order_.begin() + first, mid = begin + count / 2, end = begin + count;
  std::nth_element(begin, mid, end, [&](int a, int b) {
    return bounds_[static_cast<size_t>(a)].center[axis] <
           bounds_[static_cast<size_t>(b)].center[axis];
  });
  const int left = build(first, count / 2);
  const int right = build(first + count / 2, count - count / 2);
  nodes_[static_cast<size_t>(at)].left = left;
  nodes_[static_cast<size_t>(at)].right = right;
  return at;
}

template <class Distance, class BoxDistance>
void ObstacleIndex::query(const Distance& distance, const BoxDistance& box, double reach,
                          std::vector<int>& out) const {
  const size_t start = out.size();
  out.insert(out.end(), unbounded_.begin(), unbounded_.end());
  if (!nodes_.empty()) {
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[static_cast<size_t>(stack[--top])];
      if (box(n.lo, n.hi) > reach) continue;  // every sphere is inside the box
      if (n.count > 0) {
        for (int k = n.first; k < n.first + n.count; ++k) {
          const int i = order_[static_cast<size_t>(k)];
          const BoundingSphere& b = bounds_[static_cast<size_t>(i)];
          if (distance(b.center) <= reach + b.radius) out.push_back(i);
        }
      } else {
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
    }
  }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(start), out.end());
}

void ObstacleIndex::near_point(const Vec3& p, double reach, std::vector<int>& out) const {
  query([&](const Vec3& c) { return (c - p).norm(); },
        [&](const Vec3& lo, const Vec3& hi) { return box_distance(p, lo, hi); }, reach, out);
}

void ObstacleIndex::near_segment(const Vec3& a, const Vec3& b, double reach,
                                 std::vector<int>& out) const {
  // A node's box is no nearer the segment than it is to the segment's own box: the pruning
  // test (the leaves test each sphere exactly).
  const Vec3 slo = a.cwiseMin(b), shi = a.cwiseMax(b);
  query([&](const Vec3& c) { return segment_distance(c, a, b); },
        [&](const Vec3& lo, const Vec3& hi) {
          // The gap between two boxes (0 when they overlap).
          const Vec3 gap = (lo - shi).cwiseMax(slo - hi).cwiseMax(Vec3::Zero());
          return gap.norm();
        },
        reach, out);
}

}  // namespace snookie::geometry
