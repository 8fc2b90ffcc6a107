// Reading binary STL files without assimp. The format is a fixed layout (an 80-byte header, a
// 32-bit triangle count, then 50 bytes per triangle: a normal, three corners in float, two
// attribute bytes), so a reader that checks the file's size against the count before it reads
// a triangle cannot run past its data; it needs neither assimp nor the child process that
// guards against assimp's crashes, which together take most of the load time of a large mesh.
#pragma once

#include <filesystem>
#include <optional>

#include "mesh/triangle_mesh.h"

namespace snookie::mesh {

// The triangles of a binary STL file, as assimp gives them: three vertices per triangle in file
// order (in file coordinates, neither welded nor placed) and triangle i = (3i, 3i + 1, 3i + 2);
// the normals and attribute bytes are ignored. Nothing when the file is not a binary STL by
// assimp's own test (exactly 84 + 50 · count bytes) or holds no triangle: assimp then reads
// it, or says why it cannot. Throws Error naming `file` for more triangles than
// the limit allows or a corner that is not finite, with the messages of the assimp path.
std::optional<TriangleMesh> read_binary_stl(const std::filesystem::path& file,
                                            const MeshLimits& limits);

}  // namespace snookie::mesh
