// Closed triangle meshes made in code: inputs for tests, benchmarks and the asset tool.
#pragma once

#include "math/rotation.h"
#include "mesh/triangle_mesh.h"

namespace snookie::mesh {

// An icosahedron subdivided `subdivisions` times (each time every triangle into four), its
// vertices pushed onto the sphere of `radius` [m] about the origin: 20·4^subdivisions
// triangles, all vertices on the sphere, triangles facing outwards.
TriangleMesh icosphere(double radius, int subdivisions);

// The box [-h, h] (half extents [m]) as 12 triangles facing outwards.
TriangleMesh box_mesh(const math::Vec3& half_extents);

}  // namespace snookie::mesh
