#include "mesh/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string_view>

#include "mesh/binary_stl.h"
#include "mesh/fd_io.h"
#include "world/input_error.h"

namespace snookie::mesh {
namespace {

namespace fs = std::filesystem;
using math::Vec3;

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw world::InputError(file, 0, 0, "", message);
}

// Triangulated, with points and lines split off and dropped; assimp checks its own output
// (indices in range). Vertices are welded afterwards by position alone: assimp's
// JoinIdenticalVertices also compares normals and texture coordinates, which keeps the corners
// of a faceted mesh apart and the mesh open.
constexpr unsigned kFlags = aiProcess_Triangulate | aiProcess_SortByPType |
                            aiProcess_ValidateDataStructure;

void configure(Assimp::Importer& importer) {
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
}

// Why assimp returned no scene, as the message of the error to throw.
std::string no_scene_message(const Assimp::Importer& importer) {
  std::string why = importer.GetErrorString();
  if (why.empty() || why.find("No suitable reader") != std::string::npos) {
    return "no reader could parse the file (an unknown format, or malformed); expected an OBJ, "
           "STL, PLY, glTF/GLB or OFF file";
  }
  if (why.back() == '.') why.pop_back();
  return "cannot read the mesh: " + why;
}

// A problem with the file found while collecting its triangles; carries only the message, the
// caller names the file.
struct CollectError {
  std::string message;
};

// Walks the scene graph and hands every vertex (node transforms applied, in assimp's float)
// and every triangle (indices counted across meshes) to `out`, which has
// begin_mesh(vertices, faces), vertex(aiVector3D), triangle(std::array<int, 3>) and the
// vertices and triangles handed so far.
template <typename Sink>
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, Sink& out,
             const MeshLimits& limits) {
  const aiMatrix4x4 to_root = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    if (node.mMeshes[i] >= scene.mNumMeshes) throw CollectError{"a node refers to a mesh that does not exist"};
    const aiMesh& m = *scene.mMeshes[node.mMeshes[i]];
    if (!(m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    if (out.triangles() + m.mNumFaces > limits.max_triangles) {
      throw CollectError{"the mesh has more than " + std::to_string(limits.max_triangles) +
                         " triangles; expected at most that many"};
    }
    const auto base = static_cast<long long>(out.vertices());
    out.begin_mesh(m.mNumVertices, m.mNumFaces);
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiVector3D& raw = m.mVertices[v];
      // Checked before any transform, which would smear one bad coordinate over all three.
      if (!std::isfinite(raw.x) || !std::isfinite(raw.y) || !std::isfinite(raw.z)) {
        throw CollectError{fmt::format("vertex {} is ({}, {}, {}); expected finite coordinates",
                                       static_cast<long long>(out.vertices()), raw.x, raw.y, raw.z)};
      }
      out.vertex(to_root * raw);
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) {
        const unsigned idx = face.mIndices[k];
        // An index past the mesh's vertices stays out of range, for validate() to report.
        t[static_cast<std::size_t>(k)] = idx < m.mNumVertices ? static_cast<int>(base + idx) : -1;
      }
      out.triangle(t);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) {
    if (node.mChildren[c]) collect(scene, *node.mChildren[c], to_root, out, limits);
  }
}

// Collects straight into a mesh.
struct MeshSink {
  TriangleMesh& mesh;
  std::size_t vertices() const { return mesh.vertices.size(); }
  std::size_t triangles() const { return mesh.triangles.size(); }
  void begin_mesh(std::size_t nv, std::size_t nf) {
    mesh.vertices.reserve(mesh.vertices.size() + nv);
    mesh.triangles.reserve(mesh.triangles.size() + nf);
  }
  void vertex(const aiVector3D& p) { mesh.vertices.emplace_back(p.x, p.y, p.z); }
  void triangle(const std::array<int, 3>& t) { mesh.triangles.push_back(t); }
};

// Places the collected mesh and prepares it.
TriangleMesh finish_mesh(TriangleMesh mesh, const std::string& file, const MeshPlacement& placement,
                         const MeshLimits& limits) {
  if (mesh.triangles.empty()) fail(file, "the file has no triangles; expected a triangle mesh");
  validate(mesh, limits);  // before placing, so that messages show the file's own coordinates
  const Vec3 s = placement.unit * placement.scale;
  const math::Mat3 R = placement.rotation.toRotationMatrix();
  for (Vec3& v : mesh.vertices) v = placement.position + R * s.cwiseProduct(v);
  prepare(mesh, limits);
  return mesh;
}

TriangleMesh empty_mesh_for(const std::string& file) {
  TriangleMesh mesh;
  mesh.source = file;
  mesh.name = fs::path(file).filename().string();
  return mesh;
}

// --- Reading in a child process -------------------------------------------------------------
// assimp 5.2's importers abort() (an ai_assert compiled in) or fault on some malformed files
// (found by fuzzing; tests/data/malformed_meshes/ply_face_past_vertices.ply), which would take
// the whole simulator down. So load_mesh lets a forked child run assimp and stream the
// triangles back through a pipe; a child that dies becomes an InputError naming the file.
//
// The stream is a sequence of records, each a one-byte tag and a 64-bit count:
//   'M' n: a mesh of at most n vertices follows (so that the reader can reserve)
//   'V' n: n vertices, 3 floats each, in assimp's single precision (converted exactly)
//   'T' n: n triangles, 3 int32 each, indices counted across meshes
//   'E' n: an error message of n bytes; the end
//   'D' 0: done
// Both ends are this process's code on this machine, so the byte order is the native one.

struct RecordHeader {
  char tag;
  std::uint64_t count;
};

bool write_record(int fd, char tag, std::uint64_t count, const void* data, std::size_t size) {
  return write_all(fd, &tag, 1) && write_all(fd, &count, sizeof count) &&
         (size == 0 || write_all(fd, data, size));
}


// Collects into the pipe, in chunks.
class PipeSink {
 public:
  explicit PipeSink(int fd) : fd_(fd) {
    verts_.reserve(3 * kChunk);
    tris_.reserve(3 * kChunk);
  }
  std::size_t vertices() const { return vertices_; }
  std::size_t triangles() const { return triangles_; }
  void begin_mesh(std::size_t nv, std::size_t /*nf*/) {
    flush();
    send('M', nv, nullptr, 0);
  }
  void vertex(const aiVector3D& p) {
    if (!tris_.empty()) flush();
    verts_.insert(verts_.end(), {p.x, p.y, p.z});
    ++vertices_;
    if (verts_.size() >= 3 * kChunk) flush();
  }
  void triangle(const std::array<int, 3>& t) {
    if (!verts_.empty()) flush();
    tris_.insert(tris_.end(), t.begin(), t.end());
    ++triangles_;
    if (tris_.size() >= 3 * kChunk) flush();
  }
  void flush() {
    if (!verts_.empty()) send('V', verts_.size() / 3, verts_.data(), verts_.size() * sizeof(float));
    if (!tris_.empty()) send('T', tris_.size() / 3, tris_.data(), tris_.size() * sizeof(std::int32_t));
    verts_.clear();
    tris_.clear();
  }

 private:
  static constexpr std::size_t kChunk = 1 << 15;  // vertices or triangles per record
  void send(char tag, std::uint64_t count, const void* data, std::size_t size) {
    // The parent stopped reading (it threw, or was interrupted): nothing left to do.
    if (!write_record(fd_, tag, count, data, size)) ::_exit(3);
  }
  int fd_;
  std::size_t vertices_ = 0, triangles_ = 0;
  std::vector<float> verts_;
  std::vector<std::int32_t> tris_;
};

// The child's whole life: read the file, stream what it holds, and leave through _exit, which
// runs no atexit handlers or static destructors of the parent's copy (nor frees the scene).
[[noreturn]] void child_main(int fd, const std::string& file, const MeshLimits& limits) {
  // A fault dies of its signal, for the parent to name: the handlers the parent installed (a
  // crash reporter, a sanitizer's, a fuzzer's) must not run in the child.
  for (const int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGILL, SIGFPE}) ::signal(sig, SIG_DFL);
  std::string error;
  try {
    Assimp::Importer importer;
    configure(importer);
    const aiScene* scene = nullptr;
    try {
      scene = importer.ReadFile(file, kFlags);
    } catch (const std::exception& e) {
      throw CollectError{std::string("cannot read the mesh: ") + e.what()};
    }
    if (!scene) throw CollectError{no_scene_message(importer)};
    PipeSink sink(fd);
    if (scene->mRootNode) collect(*scene, *scene->mRootNode, aiMatrix4x4(), sink, limits);
    sink.flush();
    ::_exit(write_record(fd, 'D', 0, nullptr, 0) ? 0 : 3);
  } catch (const CollectError& e) {
    error = e.message;
  } catch (const std::exception& e) {
    error = std::string("cannot read the mesh: ") + e.what();
  } catch (...) {
    error = "cannot read the mesh: the importer threw an unknown exception";
  }
  ::_exit(write_record(fd, 'E', error.size(), error.data(), error.size()) ? 0 : 3);
}

// The child and our end of its pipe; the child is killed and reaped if the parent leaves early
// (an exception while reading), so that no zombie is left behind.
class Child {
 public:
  Child(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child() {
    close_pipe();
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      (void)wait();
    }
  }
  int fd() const { return fd_; }
  void kill() {
    if (pid_ > 0) ::kill(pid_, SIGKILL);
  }
  void close_pipe() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  // The child's wait status, once; -1 if it cannot be had (SIGCHLD ignored, say).
  int wait() {
    int status = 0;
    pid_t r;
    do {
      r = ::waitpid(pid_, &status, 0);
    } while (r < 0 && errno == EINTR);
    pid_ = -1;
    return r < 0 ? -1 : status;
  }

 private:
  pid_t pid_;
  int fd_;
};

// The file's vertices (in file coordinates, not yet placed) and triangles, read by assimp in a
// child process.
TriangleMesh read_in_child(const std::string& file, const MeshLimits& limits) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    fail(file, fmt::format("cannot start the mesh importer: pipe: {}", std::strerror(errno)));
  }
  // A larger pipe means fewer switches between the two processes for a large mesh (Linux;
  // the default 64 KiB works too).
#ifdef F_SETPIPE_SZ
  (void)::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);
#endif
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    fail(file, fmt::format("cannot start the mesh importer: fork: {}", std::strerror(err)));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], file, limits);
  }
  ::close(fds[1]);
  Child child(pid, fds[0]);

  // Every read waits at most until the import's deadline; a child that has not sent the whole
  // mesh by then is killed.
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(limits.import_timeout));
  bool timed_out = false;
  auto read = [&](void* data, std::size_t size) {
    const ReadStatus r = read_all_before(child.fd(), data, size, deadline);
    timed_out = r == ReadStatus::kTimedOut;
    return r == ReadStatus::kDone;
  };
  TriangleMesh mesh = empty_mesh_for(file);
  std::vector<float> buffer;
  RecordHeader h{};
  bool done = false;
  std::string error;
  while (!done && read(&h.tag, 1) && read(&h.count, sizeof h.count)) {
    switch (h.tag) {
      case 'M':
        // A reservation only, never more than the limit allows.
        mesh.vertices.reserve(mesh.vertices.size() + std::min<std::uint64_t>(h.count, 3 * limits.max_triangles));
        continue;
      case 'V': {
        if (h.count > (1U << 20)) break;
        buffer.resize(3 * h.count);
        if (!read(buffer.data(), buffer.size() * sizeof(float))) break;
        for (std::size_t i = 0; i < buffer.size(); i += 3) mesh.vertices.emplace_back(buffer[i], buffer[i + 1], buffer[i + 2]);
        continue;
      }
      case 'T': {
        if (h.count > (1U << 20) || mesh.triangles.size() + h.count > limits.max_triangles) break;
        const std::size_t at = mesh.triangles.size();
        mesh.triangles.resize(at + h.count);  // std::array<int, 3> is three packed ints
        if (!read(mesh.triangles.data() + at, h.count * sizeof(mesh.triangles[0]))) break;
        continue;
      }
      case 'E':
        if (h.count > (1U << 16)) break;
        error.resize(h.count);
        if (!read(error.data(), error.size())) break;
        fail(file, error);
      case 'D':
        done = true;
        continue;
      default:
        break;
    }
    break;  // a record that makes no sense: treated like the child's end
  }
  if (timed_out) {
    child.kill();
    fail(file, fmt::format("the mesh importer (assimp) did not finish the file within {:g} s; "
                           "expected a file it can read (a malformed file can make it loop)",
                           limits.import_timeout));
  }
  child.close_pipe();
  const int status = child.wait();
  if (done) return mesh;
  if (status >= 0 && WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = ::sigabbrev_np(sig);  // glibc: "ABRT" for SIGABRT
    fail(file, fmt::format("the mesh importer (assimp) crashed on the file, killed by signal {} "
                           "(SIG{}); expected a file it can read",
                           sig, abbrev ? abbrev : "?"));
  }
  if (status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    fail(file, fmt::format("the mesh importer (assimp) failed on the file, exit status {}; "
                           "expected a file it can read",
                           WEXITSTATUS(status)));
  }
  fail(file, "the mesh importer (assimp) ended without sending the mesh; expected a file it can read");
}

// assimp 5.2.5's PLY reader loops forever on a header without `end_header` (found by
// fuzzing, tests/fuzz/mesh_fuzz.cc); such a file is refused before assimp sees it.
void refuse_known_hangs(std::string_view head, const std::string& file) {
  if (head.substr(0, 3) == "ply" && head.find("end_header") == std::string_view::npos) {
    fail(file, "the PLY header has no end_header line; expected a PLY header closed by end_header");
  }
}

// The first bytes of a file, enough to hold any header refuse_known_hangs looks at.
std::string file_head(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

// A file assimp would give its STL reader, which reads a binary STL exactly as read_binary_stl
// does: by its extension.
bool has_stl_extension(const fs::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".stl";
}

}  // namespace

std::optional<double> unit_length(const std::string& units) {
  if (units == "m") return 1.0;
  if (units == "cm") return 1e-2;
  if (units == "mm") return 1e-3;
  return std::nullopt;
}

TriangleMesh load_mesh(const fs::path& file, const MeshPlacement& placement,
                       const MeshLimits& limits) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) fail(name, "cannot open the mesh file (no such file)");
  if (!std::ifstream(file, std::ios::binary)) fail(name, "cannot open the mesh file for reading");
  if (fs::file_size(file, ec) == 0) fail(name, "the mesh file is empty; expected a triangle mesh");
  refuse_known_hangs(file_head(file), name);
  if (has_stl_extension(file)) {
    if (std::optional<TriangleMesh> stl = read_binary_stl(file, limits)) {
      TriangleMesh mesh = empty_mesh_for(name);
      mesh.vertices = std::move(stl->vertices);
      mesh.triangles = std::move(stl->triangles);
      return finish_mesh(std::move(mesh), name, placement, limits);
    }
  }
  return finish_mesh(read_in_child(name, limits), name, placement, limits);
}

TriangleMesh load_mesh_from_memory(const void* data, std::size_t size, const std::string& format_hint,
                                   const std::string& name, const MeshPlacement& placement,
                                   const MeshLimits& limits) {
  if (size == 0) fail(name, "the mesh file is empty; expected a triangle mesh");
  refuse_known_hangs(std::string_view(static_cast<const char*>(data), std::min<std::size_t>(size, 64 * 1024)), name);
  Assimp::Importer importer;
  configure(importer);
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFileFromMemory(data, size, kFlags, format_hint.c_str());
  } catch (const std::exception& e) {
    fail(name, std::string("cannot read the mesh: ") + e.what());
  }
  if (!scene) fail(name, no_scene_message(importer));
  TriangleMesh mesh = empty_mesh_for(name);
  MeshSink sink{mesh};
  try {
    if (scene->mRootNode) collect(*scene, *scene->mRootNode, aiMatrix4x4(), sink, limits);
  } catch (const CollectError& e) {
    fail(name, e.message);
  }
  return finish_mesh(std::move(mesh), name, placement, limits);
}

}  // namespace snookie::mesh
