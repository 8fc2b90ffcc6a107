#include "mesh/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string_view>
#include <tuple>
#include <utility>

#include "mesh/binary_stl.h"
#include "mesh/import_child.h"
#include "snookie/error.h"

namespace snookie::mesh {
namespace {

namespace fs = std::filesystem;
using math::Vec3;

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw Error(file, 0, 0, "", message);
}

// The meshes the importer read, in file coordinates, by file (its absolute path, size and
// modification time) and limits: a batch that places one file in thousands of worlds starts
// the importer once. Bounded: at most kCachedMeshes files of up to kCachedTriangles each.
struct ImportKey {
  std::string path;
  std::uintmax_t size = 0;
  std::int64_t mtime = 0;
  std::size_t max_triangles = 0;
  double max_coordinate = 0;
  bool operator<(const ImportKey& o) const {
    return std::tie(path, size, mtime, max_triangles, max_coordinate) <
           std::tie(o.path, o.size, o.mtime, o.max_triangles, o.max_coordinate);
  }
};
constexpr std::size_t kCachedMeshes = 32, kCachedTriangles = 1'000'000;
std::mutex import_cache_mutex;
std::map<ImportKey, std::shared_ptr<const TriangleMesh>> import_cache;

ImportKey import_key(const fs::path& file, const MeshLimits& limits) {
  std::error_code ec;
  ImportKey k;
  k.path = fs::absolute(file, ec).lexically_normal().string();
  k.size = fs::file_size(file, ec);
  k.mtime = static_cast<std::int64_t>(fs::last_write_time(file, ec).time_since_epoch().count());
  k.max_triangles = limits.max_triangles;
  k.max_coordinate = limits.max_coordinate;
  return k;
}

std::shared_ptr<const TriangleMesh> imported_before(const ImportKey& key) {
  std::lock_guard<std::mutex> lock(import_cache_mutex);
  const auto it = import_cache.find(key);
  return it == import_cache.end() ? nullptr : it->second;
}

void remember_import(const ImportKey& key, const TriangleMesh& mesh) {
  if (mesh.triangles.size() > kCachedTriangles) return;
  std::lock_guard<std::mutex> lock(import_cache_mutex);
  if (import_cache.size() >= kCachedMeshes) import_cache.clear();
  import_cache[key] = std::make_shared<const TriangleMesh>(mesh);
}

// Triangulated, with points and lines split off and dropped; assimp checks its own output
// (indices in range). Vertices are welded afterwards by position alone: assimp's
// JoinIdenticalVertices also compares normals and texture coordinates, which keeps the corners
// of a faceted mesh apart and the mesh open.
constexpr unsigned kFlags =
    aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;

void configure(Assimp::Importer& importer) {
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
}

// A file name's extension or a format hint (".STL", "obj", ...) in lower case, without the dot.
std::string format_of(const std::string& extension) {
  std::string ext;
  for (const char c : extension) {
    if (c != '.') ext += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return ext;
}

// An error assimp reported while reading a file with this extension ("obj", ".STL", ...), as
// the message of the error to throw: its words, and what the file should have been.
std::string read_failure(std::string why, const std::string& extension) {
  while (!why.empty() && (why.back() == '.' || why.back() == '\n' || why.back() == ' '))
    why.pop_back();
  std::string format = format_of(extension);
  if (format == "gltf" || format == "glb") {
    format = "glTF/GLB";
  } else {
    for (char& c : format) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return "cannot read the mesh: " + why + "; expected a well-formed " +
         (format.empty() ? "mesh" : format) + " file with at least one triangle";
}

// Why assimp returned no scene, as the message of the error to throw.
std::string no_scene_message(const Assimp::Importer& importer, const std::string& extension) {
  const std::string why = importer.GetErrorString();
  if (why.empty() || why.find("No suitable reader") != std::string::npos) {
    return "no reader could parse the file (an unknown format, or malformed); expected an OBJ, "
           "STL, PLY, glTF/GLB or OFF file";
  }
  return read_failure(why, extension);
}

// Walks the scene graph and hands every vertex (node transforms applied, in assimp's float)
// and every triangle (indices counted across meshes) to `out`, which has begin_mesh(vertices),
// vertex(x, y, z), triangle(std::array<int, 3>) and the vertices and triangles handed so far
// (a MeshStreamWriter, or MeshSink below). Throws ImportError.
template <typename Sink>
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, Sink& out,
             const MeshLimits& limits) {
  const aiMatrix4x4 to_root = parent * node.mTransformation;
  // A node that mirrors (a negative scale) turns its triangles inside out: their corners are
  // taken in the other order, so that every part keeps the orientation its file gives it.
  const bool mirrored = to_root.Determinant() < 0;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    if (node.mMeshes[i] >= scene.mNumMeshes)
      throw ImportError("a node refers to a mesh that does not exist");
    const aiMesh& m = *scene.mMeshes[node.mMeshes[i]];
    if (!(m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    if (out.triangles() + m.mNumFaces > limits.max_triangles) {
      throw ImportError("the mesh has more than " + std::to_string(limits.max_triangles) +
                        " triangles; expected at most that many");
    }
    // Triangles use at most three vertices each; more can only be unused, and a file that
    // lists hundreds of millions would exhaust memory on the way.
    if (out.vertices() + m.mNumVertices > 3 * limits.max_triangles) {
      throw ImportError("the mesh has more than " + std::to_string(3 * limits.max_triangles) +
                        " vertices; expected at most three per triangle allowed (" +
                        std::to_string(limits.max_triangles) + ")");
    }
    const auto base = static_cast<long long>(out.vertices());
    out.begin_mesh(m.mNumVertices);
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiVector3D& raw = m.mVertices[v];
      // Checked before any transform, which would smear one bad coordinate over all three.
      if (!std::isfinite(raw.x) || !std::isfinite(raw.y) || !std::isfinite(raw.z)) {
        throw ImportError(fmt::format("vertex {} is ({}, {}, {}); expected finite coordinates",
                                      static_cast<long long>(out.vertices()), raw.x, raw.y, raw.z));
      }
      const aiVector3D p = to_root * raw;
      out.vertex(p.x, p.y, p.z);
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
      if (mirrored) std::swap(t[1], t[2]);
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
  void begin_mesh(std::size_t nv) { mesh.vertices.reserve(mesh.vertices.size() + nv); }
  void vertex(float x, float y, float z) { mesh.vertices.emplace_back(x, y, z); }
  void triangle(const std::array<int, 3>& t) { mesh.triangles.push_back(t); }
};

// Names the collected mesh after its file, places it and prepares it.
TriangleMesh finish_mesh(TriangleMesh mesh, const std::string& file, const MeshPlacement& placement,
                         const MeshLimits& limits) {
  mesh.source = file;
  mesh.name = fs::path(file).filename().string();
  if (mesh.triangles.empty()) fail(file, "the file has no triangles; expected a triangle mesh");
  validate(mesh, limits);  // before placing, so that messages show the file's own coordinates
  const Vec3 s = placement.unit * placement.scale;
  const math::Mat3 R = placement.rotation.toRotationMatrix();
  for (Vec3& v : mesh.vertices) v = placement.position + R * s.cwiseProduct(v);
  prepare(mesh, limits);
  return mesh;
}

// The importer's side, in snookie-mesh-import: assimp reads the file and the triangles go down the
// pipe.
void import_with_assimp(MeshStreamWriter& out, const std::string& file, const MeshLimits& limits) {
  Assimp::Importer importer;
  configure(importer);
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(file, kFlags);
  } catch (const std::exception& e) {
    throw ImportError(read_failure(e.what(), fs::path(file).extension().string()));
  }
  if (!scene) throw ImportError(no_scene_message(importer, fs::path(file).extension().string()));
  if (scene->mRootNode) collect(*scene, *scene->mRootNode, aiMatrix4x4(), out, limits);
}

// Whether `word` occurs in the file, read in chunks that overlap by the word's length.
bool file_contains(const fs::path& file, std::string_view word) {
  std::ifstream in(file, std::ios::binary);
  std::string chunk;
  std::string buffer(64 * 1024, '\0');
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    chunk.append(buffer, 0, got);
    if (chunk.find(word) != std::string::npos) return true;
    chunk.erase(0, chunk.size() > word.size() ? chunk.size() - word.size() : 0);
  }
  return false;
}

// assimp 5.2.5's PLY reader loops forever on a header without `end_header` (found by
// fuzzing, tests/fuzz/mesh_fuzz.cc); such a file is refused before assimp sees it. The whole
// file is searched if need be: comments can make a header long.
void refuse_known_hangs(const fs::path& file, const std::string& name) {
  char magic[3] = {};
  std::ifstream(file, std::ios::binary).read(magic, 3);
  if (std::string_view(magic, 3) == "ply" && !file_contains(file, "end_header")) {
    fail(name, "the PLY header has no end_header line; expected a PLY header closed by end_header");
  }
}

// A file assimp would give its STL reader, which reads a binary STL exactly as read_binary_stl
// does: by its extension.
bool has_stl_extension(const fs::path& file) {
  return format_of(file.extension().string()) == "stl";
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
  if (!fs::is_regular_file(file, ec)) {
    fail(name,
         "cannot open the mesh file (no such file); expected an existing file (a world file's "
         "paths are relative to the world file)");
  }
  if (!std::ifstream(file, std::ios::binary)) {
    fail(name, "cannot open the mesh file for reading; expected a file this user may read");
  }
  if (fs::file_size(file, ec) == 0) fail(name, "the mesh file is empty; expected a triangle mesh");
  refuse_known_hangs(file, name);
  if (has_stl_extension(file)) {
    if (std::optional<TriangleMesh> stl = read_binary_stl(file, limits)) {
      return finish_mesh(std::move(*stl), name, placement, limits);
    }
  }
  const ImportKey key = import_key(file, limits);
  if (std::shared_ptr<const TriangleMesh> cached = imported_before(key)) {
    return finish_mesh(TriangleMesh(*cached), name, placement, limits);
  }
  const std::string& importer = mesh_importer_program();
  if (importer.empty()) fail(name, missing_importer_message());
  TriangleMesh mesh = import_in_program(name, limits, importer, importer_arguments(name, limits));
  remember_import(key, mesh);
  return finish_mesh(std::move(mesh), name, placement, limits);
}

void serve_mesh_import(int fd, const std::string& file, const MeshLimits& limits) {
  serve_import(fd, limits, [&](MeshStreamWriter& out) { import_with_assimp(out, file, limits); });
}

}  // namespace snookie::mesh
