// Nearest point on a triangle mesh, in double precision: a bounding-volume hierarchy over the
// triangles (four children per node, split by the binned surface-area heuristic), each child
// bounded by a float axis-aligned box and a float oriented box (its thin side along the
// patch's normal), built once, walked nearest-child-first with the best distance so far
// pruning children, starting from the previous answer's triangle or a coarse grid's upper
// bound; the bounds only ever underestimate a distance, the triangle tests and the answer are
// in double. For a closed mesh the distance is signed (negative inside),
// the sign taken from the angle-weighted pseudo-normal of the face, edge or vertex the nearest
// point lies on (Bærentzen and Aanæs, "Signed distance computation using the angle weighted
// pseudonormal", IEEE TVCG 11(3), 2005). Bullet's own mesh distances are unsigned, flip the
// normal inside and cost milliseconds on 20k triangles (TOOLCHAIN.md §3).
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

#include "math/rotation.h"
#include "mesh/triangle_mesh.h"

namespace snookie::mesh {

struct NearestPoint {
  math::Vec3 point = math::Vec3::Zero();  // nearest point on the surface [m]
  // Closed mesh: outward unit normal (from the surface towards the query point outside, away
  // from it inside). Open mesh: the unit normal facing the query point. [-]
  math::Vec3 normal = math::Vec3::UnitX();
  double distance = 0;  // signed for a closed mesh (negative inside), unsigned for an open one [m]
  int triangle = -1;    // index into TriangleMesh::triangles
};

// Where the nearest point of a triangle lies: inside the face, on edge k (from corner k to
// corner k+1 mod 3) or at corner k.
enum class Feature { kFace, kEdge, kVertex };
struct TrianglePoint {
  math::Vec3 point = math::Vec3::Zero();
  Feature feature = Feature::kFace;
  int index = 0;  // the edge or corner
};
// The nearest point of triangle (a, b, c) to p: by its Voronoi regions (Ericson, Real-Time
// Collision Detection, 5.1.5), or by candidates for a sliver.
TrianglePoint closest_point_on_triangle(const math::Vec3& p, const math::Vec3& a,
                                        const math::Vec3& b, const math::Vec3& c);
// The two ways. The regions' tests are differences of products of edge lengths, which cancel
// catastrophically on a sliver (a point on a triangle 1 long and 1e-9 wide came out 0.048 from
// it); the candidates (the nearest point of each edge, and the projection onto the plane where
// it falls inside) are each computed without cancellation, and the nearest is taken.
TrianglePoint closest_point_by_regions(const math::Vec3& p, const math::Vec3& a,
                                       const math::Vec3& b, const math::Vec3& c);
TrianglePoint closest_point_by_candidates(const math::Vec3& p, const math::Vec3& a,
                                          const math::Vec3& b, const math::Vec3& c);
// A sliver: its height over its longest edge is below 1e-3 (|(b - a) × (c - a)|² < 1e-6 L⁴),
// where the regions' relative rounding (about 1e-16 / (h/L)²) could start to show.
bool is_sliver(const math::Vec3& a, const math::Vec3& b, const math::Vec3& c);

struct Aabb {
  math::Vec3 lo = math::Vec3::Constant(std::numeric_limits<double>::infinity());
  math::Vec3 hi = math::Vec3::Constant(-std::numeric_limits<double>::infinity());
};

class MeshQuery {
 public:
  // The mesh must have passed mesh::prepare (valid indices, finite vertices, no zero-area
  // triangles).
  explicit MeshQuery(std::shared_ptr<const TriangleMesh> mesh);

  NearestPoint nearest(const math::Vec3& p) const;
  // Starting from a triangle believed near p (the previous answer for a moving point) gives a
  // tight bound from the first step; the answer is the same.
  NearestPoint nearest(const math::Vec3& p, int hint_triangle) const;

  // The point of the segment p0 + s (p1 - p0), s in [0, 1], nearest to the surface: its s, and
  // its nearest surface point as nearest() gives it (signed for a closed mesh; distance 0 where
  // the segment meets the surface). The same walk over the tree, the children's boxes bounding
  // the segment's distance exactly (segment_box_distance2) and each triangle tested against the
  // segment (closest_segment_triangle). `hint_triangle` as for nearest().
  struct SegmentNearest {
    double s = 0;
    NearestPoint surface;
  };
  SegmentNearest nearest_to_segment(const math::Vec3& p0, const math::Vec3& p1,
                                    int hint_triangle = -1) const;

  // An upper bound on the unsigned distance from p to the surface [m], in constant time from a
  // coarse grid over the mesh's box (about a cell per four triangles, at most 32 768): each
  // cell holds the nearest surface point of its centre, and p is no farther from the surface
  // than from that point. Inside the box it is within a cell's diagonal of the distance. A
  // query without a hint starts from it, instead of from no bound at all.
  double distance_bound(const math::Vec3& p) const;

  const TriangleMesh& mesh() const { return *mesh_; }
  const Aabb& bounds() const { return bounds_; }
  // A sphere around every vertex [m].
  const math::Vec3& bounding_center() const { return center_; }
  double bounding_radius() const { return radius_; }
  std::size_t node_count() const { return nodes_.size(); }
  // The memory the query holds besides the mesh: tree, triangle copies, pseudo-normals [bytes].
  std::size_t memory_bytes() const;

 private:
  // Four children per node, their boxes side by side so that one pass computes all four box
  // distances. The boxes are in float, relative to center_ in box_scale_ units and rounded
  // outwards, so they only ever underestimate a distance and prune safely; the triangle tests
  // stay in double.
  // A child code >= 0 is a node index, < 0 the triangle slot ~code; an unused slot has an
  // empty box (lo = +inf, hi = -inf), which is infinitely far. A child node of at most four
  // triangles (whose children are all triangles, in consecutive slots) has its first slot in
  // `leaf`, -1 otherwise: its triangles are fetched together with it, a level early.
  struct alignas(64) Node {
    float lo[3][4];
    float hi[3][4];
    int child[4];
    int leaf[4];
  };
  // Each node's children also have oriented boxes, in a parallel array: three float axes
  // (orthonormal up to rounding; axis k, component j, child i in axis[k][j][i]) and the
  // interval of the child's corners' projections on each, rounded outwards and padded. Far
  // from a curved surface, the thin side of a patch's oriented box bounds the distance far
  // more tightly than its axis-aligned box; a child's bound is the larger of the two.
  struct alignas(64) Oriented {
    float axis[3][3][4];
    float lo[3][4];
    float hi[3][4];
  };
  // The triangle's index rides along with its corners: when a triangle becomes the nearest so
  // far, its pseudo-normals are fetched at once, and are in cache when the walk ends.
  struct Tri {
    math::Vec3 a, b, c;
    int triangle;
    bool sliver;  // is_sliver, decided once
  };
  struct Box;
  struct BuildItem;
  struct Split;
  struct Range;
  void compute_normals();
  void find_vertex_fans(const OutgoingEdges& out);
  std::size_t fan_bytes() const;
  void build_tree();
  void fit_oriented_boxes();
  void build_bound_grid();
  math::Vec3 grid_center(int x, int y, int z) const;
  std::size_t grid_cell(int x, int y, int z) const;
  static int split_node(std::vector<BuildItem>& items, const Range& whole, Range* parts);
  static int build(std::vector<Node>& nodes, int& levels, std::vector<BuildItem>& items,
                   const Range& range, int level);
  static void fill(Node& node, const Range* parts, int count, const int* child);
  NearestPoint finish(const math::Vec3& p, int slot, const TrianglePoint& tp) const;

  std::shared_ptr<const TriangleMesh> mesh_;
  std::vector<Node> nodes_;         // nodes_[0] is the root
  std::vector<Oriented> oriented_;  // per node
  std::vector<Tri> tris_;           // triangles in slot (tree) order
  std::vector<int> slot_of_;        // triangle index -> slot
  // Pseudo-normals, per triangle index: face, then edges 0..2; per vertex.
  std::vector<math::Vec3> face_normal_;
  std::vector<std::array<math::Vec3, 3>> edge_normal_;
  std::vector<math::Vec3> vertex_normal_;
  // A closed mesh's vertices where parts meet at a point only: each fan's normal.
  std::unordered_map<int, std::vector<math::Vec3>> fan_normals_;
  Aabb bounds_;
  // The grid of distance_bound over bounds_: per cell, the nearest surface point of its
  // centre, relative to center_, in float; the largest rounding of those points.
  std::vector<std::array<float, 3>> grid_;
  double grid_slack_ = 0;
  std::array<int, 3> grid_cells_{};
  math::Vec3 grid_scale_ = math::Vec3::Zero();  // cells per metre, per axis
  math::Vec3 center_ = math::Vec3::Zero();
  double radius_ = 0;
  // The float boxes' unit, a power of two [1/m]: boxes are (x - center_) · box_scale_, in which
  // the radius is in [1, 2), so that their squared distances are normal floats (see
  // child_distances2 in the source).
  double box_scale_ = 1, box_scale2_ = 1;
  // Added to the scale of a query's float margin: the rounding of every corner and query
  // point less center_ (2^-53 of |center_| per coordinate, twice), which the boxes, made from
  // those differences, do not hold. Negligible unless the mesh is far from the origin against
  // its size (a millimetre mesh 1e9 m out).
  double offset_slack_ = 0;
  int depth_ = 0;  // levels of nodes below the root, for the traversal stack
};

}  // namespace snookie::mesh
