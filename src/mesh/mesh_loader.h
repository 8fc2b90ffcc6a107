// Loading triangle meshes from files (OBJ, STL ASCII and binary, PLY, glTF/GLB, OFF and what
// else assimp reads) into a TriangleMesh placed in the world. The only place that sees assimp.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "math/rotation.h"
#include "mesh/triangle_mesh.h"

namespace snookie::mesh {

// From file coordinates to world coordinates: p_W = position + rotation · (scale ∘ (unit · p)).
struct MeshPlacement {
  double unit = 1;                               // metres per file unit [m]
  math::Vec3 scale = math::Vec3::Ones();         // per axis, positive [-]
  math::Quat rotation = math::Quat::Identity();  // R_W,mesh
  math::Vec3 position = math::Vec3::Zero();      // [m]
};

// Metres per unit for "m", "cm", "mm"; nothing for another name.
std::optional<double> unit_length(const std::string& units);

// Loads every triangle of every mesh in the file's scene graph (node transforms applied;
// polygons triangulated; points and lines ignored), places it, and runs mesh::prepare.
// Throws Error naming the file for a missing or unreadable file, a file assimp
// cannot parse, a file without triangles, or a mesh that fails validation. assimp runs in a
// child process (snookie-mesh-import, mesh/import_child.h) that streams the triangles back
// through a pipe, so that an importer that aborts or faults on a malformed file (assimp 5.2
// does, on some binary PLY) gives an Error naming the file and the signal rather than
// ending the program. Safe to call from several threads at once. A binary STL file
// (by its extension and size) is read directly instead, to the same mesh (mesh/binary_stl.h).
TriangleMesh load_mesh(const std::filesystem::path& file, const MeshPlacement& placement = {},
                       const MeshLimits& limits = {});

// snookie-mesh-import's work: reads `file` with assimp and streams its triangles to `fd` as
// load_mesh's child (mesh/import_child.h); does not return.
[[noreturn]] void serve_mesh_import(int fd, const std::string& file, const MeshLimits& limits);

}  // namespace snookie::mesh
