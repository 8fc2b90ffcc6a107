// A triangle mesh as plain data, in double precision: what the mesh loader produces and what the
// nearest-surface query and the collision adapter read. No third-party types.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "math/rotation.h"

namespace snookie::mesh {

struct TriangleMesh {
  std::string name;                  // for messages (the obstacle's or the file's)
  std::string source;                // the file it was loaded from; empty when made in code
  std::vector<math::Vec3> vertices;  // [m]
  std::vector<std::array<int, 3>> triangles;  // vertex indices, counter-clockwise seen from outside
  // Every edge is shared by exactly two triangles that traverse it in opposite directions, so
  // the mesh bounds a volume and a point can be inside it.
  bool closed = false;
};

struct MeshLimits {
  // Guard against files that would exhaust memory or make queries crawl.
  std::size_t max_triangles = 5'000'000;
  // Largest |coordinate| in the file's units: far beyond any real obstacle (1000 km in mm), and
  // far enough below the float range that the query tree's box areas stay finite. Corrupted
  // binary files carry values near 1e38.
  double max_coordinate = 1e9;
  // Time the importer (assimp, in its child process) has to read the file and send the mesh
  // [s]: a malformed file can make it loop. A million-triangle OBJ takes a few seconds.
  double import_timeout = 120;
  // Address space the importer's child may take beyond its size at start [bytes]: a malformed
  // file can make assimp ask for gigabytes (a 26 kB PLY found by fuzzing took 11 GB and 45 s
  // before it failed). A million-triangle OBJ takes about 0.85 GB, so the largest mesh
  // max_triangles allows fits. Not enforced in sanitizer builds, whose shadow memory is
  // address space too (import_memory_is_limited()).
  std::size_t import_memory = std::size_t{6} << 30;
};

// Merges vertices with identical coordinates and renumbers the triangles; returns how many
// vertices were merged away. STL and meshes with per-face normals repeat every corner.
std::size_t weld_vertices(TriangleMesh& mesh);

// Drops triangles with a repeated vertex or zero area (collinear corners, relative to the
// longest edge); returns how many were dropped.
std::size_t drop_degenerate_triangles(TriangleMesh& mesh);

// The directed edges of the triangles (a -> b, b -> c, c -> a) grouped by the vertex they
// leave, as a compressed table: vertex v's edges are h in [start[v], start[v + 1]), running to
// end[h] in triangle tri[h], in order of end (then of tri). The edges from one vertex to
// another are found by a binary search of the first's, so that a vertex of thousands of
// triangles (a cone's tip) costs a logarithm per lookup, not thousands. Every index must be a
// valid vertex.
struct OutgoingEdges {
  std::vector<int> start, end, tri;
  // The edges from -> to: h in [first, second).
  std::pair<int, int> between(int from, int to) const;
};
OutgoingEdges outgoing_edges(const TriangleMesh& mesh);

// Whether every edge is shared by exactly two consistently oriented triangles (false for a
// triangle with a vertex index out of range).
bool is_closed(const TriangleMesh& mesh);

// Sets `closed`, and orients a closed mesh's parts (its edge-connected components) so that
// its triangles face out of the solid: a part that no other part holds faces outwards
// (positive enclosed volume), a part inside one other part (a hollow's inner wall) faces into
// the hollow, one inside two faces outwards again, and so on. A part holds another when every
// one of up to eight of the other's corners, spread over it, has a winding number about the
// part of magnitude above one half: parts that cross each other (overlapping solids from one
// file) hold none. A part that encloses no volume (a sheet welded to its own back) leaves the
// whole mesh open: it has no inside.
void classify(TriangleMesh& mesh);

// Generalised winding number of a closed mesh about p: 1 inside, 0 outside (Jacobson et al.,
// "Robust inside-outside segmentation using generalized winding numbers", 2013).
double winding_number(const TriangleMesh& mesh, const math::Vec3& p);

// Volume enclosed by a closed mesh [m³]; negative when its triangles face inwards.
double signed_volume(const TriangleMesh& mesh);

// Throws Error naming `source` unless the mesh has at least one triangle, finite
// vertices, indices in range and no more triangles than the limit allows.
void validate(const TriangleMesh& mesh, const MeshLimits& limits = {});

// Welds, drops degenerate triangles, validates and classifies: what every loaded mesh goes
// through. Throws Error when no triangle with an area is left.
void prepare(TriangleMesh& mesh, const MeshLimits& limits = {});

}  // namespace snookie::mesh
