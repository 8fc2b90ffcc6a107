// The nearest-point reference for meshes: every triangle tried. For tests and benchmarks of
// mesh::MeshQuery, which must give the same answers.
#pragma once

#include "math/rotation.h"
#include "mesh/mesh_query.h"
#include "mesh/triangle_mesh.h"

namespace snookie::mesh {

// The reference: every triangle tried, the sign of a closed mesh from its winding number
// (independent of the pseudo-normals). For tests and benchmarks.
NearestPoint nearest_brute_force(const TriangleMesh& mesh, const math::Vec3& p);
// Its unsigned part alone: the smallest squared distance from p over every triangle [m²], the
// same number (to the bit) whichever triangle attains it; `triangle` gets the first that does.
double smallest_distance2_brute_force(const TriangleMesh& mesh, const math::Vec3& p,
                                      int* triangle = nullptr);

}  // namespace snookie::mesh
