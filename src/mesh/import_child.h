// Reading a mesh file in a child process: assimp 5.2's importers abort() (an ai_assert
// compiled in) or fault on some malformed files (found by fuzzing;
// tests/data/malformed_meshes/ply_face_past_vertices.ply), which would take the whole
// simulator down. The child runs the importer and streams the vertices and triangles back
// through a pipe; a child that dies, fails or overruns its deadline becomes an Error
// naming the file. The importer itself is the caller's (mesh_loader.cc, behind assimp's wall).
//
// The child is a fresh program, snookie-mesh-import (mesh/import_main.cc), not a bare fork of
// the caller: a fork copies only the calling thread, and a lock another thread held at that
// moment stays held in the child for ever. The C++ library's locale lock is one that assimp's
// streams take whenever the program has set a global locale: loads from a program whose other
// threads were busy with streams hung until their deadline (the test
// MeshLoader.LoadsWhileOtherThreadsUseTheGlobalLocale). A program that cannot find
// snookie-mesh-import cannot load mesh files (other than binary STL, read here): the error says
// where it was looked for.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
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

// The pipe a child streams a mesh into: both ends close-on-exec, the write end above the
// standard descriptors.
std::array<int, 2> open_import_pipe(const std::string& file);
// The parent's side of an import: the file's vertices (in file coordinates, not placed) and
// triangles as the child `pid` streams them into `read_fd` (the pipe's read end; the caller has
// closed its write end), the child then reaped. The child is killed past limits.import_timeout;
// a child that dies, fails or sends too little becomes an Error naming the file.
TriangleMesh receive_import(const std::string& file, const MeshLimits& limits, int pid,
                            int read_fd);

// The file's vertices and triangles as snookie-mesh-import (`program`) reads them, started with
// `args` as the child, streaming into its standard output (serve_import there), its signals at
// their defaults. Its limits (memory, coordinates, triangles) are its own: limits.import_timeout
// is applied here.
TriangleMesh import_in_program(const std::string& file, const MeshLimits& limits,
                               const std::string& program, const std::vector<std::string>& args);

// The child's whole life: runs `import` with the importer's limits, streams what it hands over
// to `fd`, and leaves through _exit (no atexit handlers, no static destructors).
[[noreturn]] void serve_import(int fd, const MeshLimits& limits,
                               const std::function<void(MeshStreamWriter&)>& import);

// The arguments import_in_program is given for snookie-mesh-import after the program's name, and
// their reading there: the protocol's version, the limits the child applies, and the file.
std::vector<std::string> importer_arguments(const std::string& file, const MeshLimits& limits);
// The file and limits from those arguments; nothing when they are not this version's.
struct ImporterRequest {
  std::string file;
  MeshLimits limits;
};
std::optional<ImporterRequest> parse_importer_arguments(int argc, const char* const* argv);

// The snookie-mesh-import that load_mesh starts: the file named by the environment variable
// SNOOKIE_MESH_IMPORTER if set (as it is: one that cannot be run is an error), else the first
// of mesh_importer_candidates() that exists. Empty when there is none. Looked up once.
const std::string& mesh_importer_program();
// Where it is looked for, in order: beside the running program and in ../libexec/snookie from
// it; in ../libexec/snookie from the shared library's folder (an installed libsnookie.so); in
// this build's tree; in the install prefix it was configured for.
std::vector<std::string> mesh_importer_candidates();
// The message for a mesh file when none is found: where it was looked for, and what to do.
std::string missing_importer_message();

// False in a sanitizer build: its shadow memory already fills terabytes of address space, so
// the child's memory limit (an RLIMIT_AS) cannot be set there.
bool import_memory_is_limited();

}  // namespace snookie::mesh
