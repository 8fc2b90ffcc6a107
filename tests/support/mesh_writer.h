// Writing triangle meshes to files, for the asset tool, tests and benchmarks. Vertices are
// written with 17 significant digits in the text formats (exact for doubles), as floats in
// binary STL.
#pragma once

#include <filesystem>

#include "mesh/triangle_mesh.h"

namespace snookie::mesh {

// Wavefront OBJ: `v` and `f` lines.
void write_obj(const TriangleMesh& mesh, const std::filesystem::path& file);
// STL, ASCII or binary; STL has no shared vertices, so every corner is written per facet.
void write_stl(const TriangleMesh& mesh, const std::filesystem::path& file, bool binary);
// Stanford PLY, ASCII.
void write_ply(const TriangleMesh& mesh, const std::filesystem::path& file);
// Object File Format.
void write_off(const TriangleMesh& mesh, const std::filesystem::path& file);

}  // namespace snookie::mesh
