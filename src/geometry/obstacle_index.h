// A tree over the obstacles' bounding spheres, built once at load, so that the stages that ask
// "which obstacles are near this point, or this segment?" (the sensors' tangent planes, the
// hull's clearance, the obstacles Bullet collides with) touch only those, however many the
// world holds. Unbounded obstacles (walls) are always in the answer.
#pragma once

#include <vector>

#include "geometry/nearest_surface.h"
#include "math/rotation.h"

namespace snookie::geometry {

class ObstacleIndex {
 public:
  ObstacleIndex() = default;
  explicit ObstacleIndex(const std::vector<BoundingSphere>& bounds);

  // Appends to `out`, in increasing order, every i whose sphere comes within `reach` of p:
  // |p - c_i| <= reach + r_i, or whose radius is infinite.
  void near_point(const math::Vec3& p, double reach, std::vector<int>& out) const;
  // The same for the segment from a to b: dist(segment, c_i) <= reach + r_i.
  void near_segment(const math::Vec3& a, const math::Vec3& b, double reach,
                    std::vector<int>& out) const;

  size_t size() const { return bounds_.size(); }

 private:
  struct Node {
    math::Vec3 lo, hi;  // the box around its spheres [m]
    int first = 0;      // leaves: the range [first, first + count) of order_
    int count = 0;      // 0 for an inner node
    int left = 0, right = 0;
  };
  template <class Distance, class BoxDistance>
  void query(const Distance& distance, const BoxDistance& box_distance, double reach,
             std::vector<int>& out) const;
  int build(int first, int count);

  std::vector<BoundingSphere> bounds_;
  std::vector<int> order_;      // bounded obstacles, grouped by leaf
  std::vector<int> unbounded_;  // infinite radius, increasing
  std::vector<Node> nodes_;     // nodes_[0] is the root when any is bounded
};

}  // namespace snookie::geometry
