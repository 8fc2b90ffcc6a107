// Reading a mesh file in a forked child process: assimp 5.2's importers abort() (an ai_assert
// compiled in) or fault on some malformed files (found by fuzzing;
// tests/data/malformed_meshes/ply_face_past_vertices.ply), which would take the whole
// simulator down. The child runs the importer and streams the vertices and triangles back
// through a pipe; a child that dies, fails or overruns its deadline becomes an InputError
// naming the file. The importer itself is the caller's (mesh_loader.cc, behind assimp's wall).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace snookie::mesh {

// A problem with the file found by the importer; its message is reported as it is, after the
// file's name.
struct ImportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The child's end of the pipe: the importer hands it each mesh's vertices (in the importer's
// single precision) and triangles (indices counted across meshes), sent in chunks.
class MeshStreamWriter {
 public:
  explicit MeshStreamWriter(int fd);
  std::size_t vertices() const { return vertices_; }    // handed so far
  std::size_t triangles() const { return triangles_; }  // handed so far
  void begin_mesh(std::size_t vertices);  // a mesh of at most that many vertices follows
  void vertex(float x, float y, float z);
  void triangle(const std::array<int, 3>& t);
  void flush();

 private:
  void send(char tag, std::uint64_t count, const void* data, std::size_t size);
  int fd_;
  std::size_t vertices_ = 0, triangles_ = 0;
  std::vector<float> verts_;
  std::vector<std::int32_t> tris_;
};

// The file's vertices (in file coordinates, not placed) and triangles as `import` streams them
// in a child process; `import` throws ImportError (or any std::exception) when it cannot read
// the file. The child is killed past limits.import_timeout, and cannot grow its address space
// by more than limits.import_memory where import_memory_is_limited().
TriangleMesh import_in_child(const std::string& file, const MeshLimits& limits,
                             const std::function<void(MeshStreamWriter&)>& import);

// False in a sanitizer build: its shadow memory already fills terabytes of address space, so
// the child's memory limit (an RLIMIT_AS) cannot be set there.
bool import_memory_is_limited();

}  // namespace snookie::mesh
