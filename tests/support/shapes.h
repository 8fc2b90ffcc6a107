// Closed triangle meshes made in code: inputs for tests, benchmarks and the asset tool.
#pragma once

#include "math/rotation.h"
#include "mesh/triangle_mesh.h"

namespace snookie::mesh {

// An icosahedron subdivided `subdivisions` times (each time every triangle into four), its
// vertices pushed onto the sphere of `radius` [m] about the origin: 20·4^subdivisions
// triangles, all vertices on the sphere, triangles facing outwards.
TriangleMesh icosphere(double radius, int subdivisions);

// How far a mesh whose vertices lie on the sphere of `radius` about the origin (an icosphere)
// departs from it: the largest gap between a face's plane and the sphere [m] (the faces lie
// inside the sphere by at most that), and the largest angle between a face's normal and the
// radius through one of its corners [rad].
struct SphereDeparture {
  double gap = 0;
  double spread = 0;
};
SphereDeparture sphere_departure(const TriangleMesh& mesh, double radius);

// The box [-h, h] (half extents [m]) as 12 triangles facing outwards.
TriangleMesh box_mesh(const math::Vec3& half_extents);

// The cylinder of `radius` about the z axis from -half_height to half_height [m] as a prism of
// `sectors` sides, each cap a fan of triangles from its centre (long and thin for many
// sectors; the centres have `sectors` triangles each): 4·sectors triangles facing outwards.
TriangleMesh cylinder_mesh(double radius, double half_height, int sectors);

// A fractal seabed: the square [-size/2, size/2]² of `cells` × `cells` squares, two triangles
// each (2·cells² triangles, facing up), its height z = depth + relief·h(x, y), h a sum of six
// octaves of smoothed value noise (each octave twice the frequency and 0.55 times the
// amplitude of the one before; |h| < 1), drawn from `seed`. An open sheet.
TriangleMesh fractal_seabed(int cells, double size, double depth, double relief,
                            unsigned long long seed);
// Its height at (x, y), exactly as the vertices have it (between vertices the mesh is linear).
double fractal_seabed_height(double x, double y, double size, double depth, double relief,
                             unsigned long long seed);

}  // namespace snookie::mesh
