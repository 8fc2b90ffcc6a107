// The winding number of a closed part of a triangle mesh about a point, counted along a ray:
// the signed number of the part's triangles that the ray from the point along an axis crosses
// (+1 through a triangle facing along the ray, -1 through one facing against it). For a closed
// part (every directed edge's reverse in the part) this is the generalised winding number, an
// integer, for every ray that meets no edge or vertex. Each sign is decided in double with an
// error bound; a ray on which one is not certain (through an edge or a vertex, or from a point
// within rounding of the surface) is tried along the next axis, and when no axis gives a
// certain count there is no answer, for the caller to sum solid angles instead.
//
// The part's triangles are binned by their projections across the ray (a grid per axis, built
// when first needed), so that a ray tests the triangles over one cell: about √n of a part of n
// triangles, where a sum of solid angles takes all n. mesh::classify asks it whether one part
// holds another.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "math/rotation.h"
#include "mesh/triangle_mesh.h"

namespace snookie::mesh {

class RayWinding {
 public:
  // `tris`: the part's triangles, indices into mesh.triangles; the mesh must outlive this.
  RayWinding(const TriangleMesh& mesh, std::vector<int> tris);
  ~RayWinding();
  RayWinding(const RayWinding&) = delete;
  RayWinding& operator=(const RayWinding&) = delete;

  // The winding number about p, or nothing when no axis's ray gives a certain count.
  std::optional<int> operator()(const math::Vec3& p) const;

 private:
  struct Grid;
  const Grid& grid(int axis) const;
  std::optional<int> along(int axis, const math::Vec3& p) const;

  const TriangleMesh& mesh_;
  std::vector<int> tris_;
  mutable std::array<std::unique_ptr<Grid>, 3> grids_;
};

}  // namespace snookie::mesh
