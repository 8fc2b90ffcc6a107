// Loading meshes in each format written here, placing them, and the corpus of malformed mesh
// files in tests/data/malformed_meshes (each listed in its `expected.txt` with the fragment its
// error must contain).
#include "mesh/mesh_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <locale>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mesh/import_child.h"
#include "mesh/mesh_query.h"
#include "snookie/error.h"
#include "tests/support/mesh_writer.h"
#include "tests/support/shapes.h"
#include "tests/support/temp_dir.h"

namespace snookie::mesh {
namespace {

namespace fs = std::filesystem;
using math::Vec3;

using test::TempDir;

void write_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const auto n = (std::uint32_t(std::uint8_t(in[i])) << 16) |
                   (std::uint32_t(std::uint8_t(in[i + 1])) << 8) | std::uint8_t(in[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(n >> s) & 63];
  }
  if (i < in.size()) {
    std::uint32_t n = std::uint32_t(std::uint8_t(in[i])) << 16;
    if (i + 1 < in.size()) n |= std::uint32_t(std::uint8_t(in[i + 1])) << 8;
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < in.size() ? k[(n >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

// A glTF 2.0 buffer of the mesh: float positions, then 16-bit indices.
std::string gltf_buffer(const TriangleMesh& m) {
  std::string b;
  for (const Vec3& v : m.vertices) {
    for (int i = 0; i < 3; ++i) {
      const auto f = static_cast<float>(v[i]);
      b.append(reinterpret_cast<const char*>(&f), 4);
    }
  }
  for (const auto& t : m.triangles) {
    for (int k : t) {
      const auto s = static_cast<std::uint16_t>(k);
      b.append(reinterpret_cast<const char*>(&s), 2);
    }
  }
  return b;
}

// The JSON of a glTF with one node, moved by `translation`, holding the mesh.
std::string gltf_json(const TriangleMesh& m, const std::string& buffer_uri, const Vec3& lo,
                      const Vec3& hi, const Vec3& translation) {
  const std::size_t vbytes = 12 * m.vertices.size(), ibytes = 6 * m.triangles.size();
  std::ostringstream j;
  j << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
    << R"("nodes":[{"mesh":0,"translation":[)" << translation.x() << "," << translation.y() << ","
    << translation.z() << "]}],"
    << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
    << R"("buffers":[{"byteLength":)" << vbytes + ibytes << buffer_uri << "}],"
    << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)" << vbytes
    << R"(},{"buffer":0,"byteOffset":)" << vbytes << R"(,"byteLength":)" << ibytes << "}],"
    << R"("accessors":[{"bufferView":0,"componentType":5126,"count":)" << m.vertices.size()
    << R"(,"type":"VEC3","min":[)" << lo.x() << "," << lo.y() << "," << lo.z() << R"(],"max":[)"
    << hi.x() << "," << hi.y() << "," << hi.z() << "]},"
    << R"({"bufferView":1,"componentType":5123,"count":)" << 3 * m.triangles.size()
    << R"(,"type":"SCALAR"}]})";
  return j.str();
}

void write_gltf(const TriangleMesh& m, const fs::path& file, const Vec3& translation) {
  const Vec3 lo = Vec3::Constant(-0.5), hi = Vec3::Constant(0.5);
  write_bytes(file, gltf_json(m,
                              R"(,"uri":"data:application/octet-stream;base64,)" +
                                  base64(gltf_buffer(m)) + "\"",
                              lo, hi, translation));
}

void write_glb(const TriangleMesh& m, const fs::path& file, const Vec3& translation) {
  std::string json = gltf_json(m, "", Vec3::Constant(-0.5), Vec3::Constant(0.5), translation);
  while (json.size() % 4) json += ' ';
  std::string bin = gltf_buffer(m);
  while (bin.size() % 4) bin += '\0';
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const auto total = static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size());
  write_bytes(file, "glTF" + u32(2) + u32(total) + u32(static_cast<std::uint32_t>(json.size())) +
                        u32(0x4E4F534A) + json + u32(static_cast<std::uint32_t>(bin.size())) +
                        u32(0x004E4942) + bin);
}

// The unit cube, placed: the loaded vertices must be exactly the placed corners.
void expect_placed_cube(const TriangleMesh& got, const MeshPlacement& p, const Vec3& offset) {
  EXPECT_EQ(got.vertices.size(), 8U);
  EXPECT_EQ(got.triangles.size(), 12U);
  EXPECT_TRUE(got.closed);
  const Vec3 s = p.unit * p.scale;
  EXPECT_NEAR(signed_volume(got), s.prod(), 1e-12 * s.prod());
  const TriangleMesh cube = box_mesh(Vec3::Constant(0.5));
  for (const Vec3& c : cube.vertices) {
    const Vec3 want = p.position + p.rotation * s.cwiseProduct(c + offset);
    double best = 1e9;
    for (const Vec3& v : got.vertices) best = std::min(best, (v - want).norm());
    EXPECT_LT(best, 1e-12) << want.transpose();
  }
}

TEST(MeshLoader, EachFormatLoadsTheCube) {
  TempDir dir;
  const TriangleMesh cube = box_mesh(Vec3::Constant(0.5));
  MeshPlacement p;
  p.unit = 0.01;
  p.scale = Vec3(1, 2, 3);
  p.rotation = math::quat_from_rpy(0.1, 0.2, 0.3);
  p.position = Vec3(5, -1, 2);
  struct Case {
    const char* file;
    void (*write)(const TriangleMesh&, const fs::path&);
  };
  const Case cases[] = {
      {"cube.obj", [](const TriangleMesh& m, const fs::path& f) { write_obj(m, f); }},
      {"cube_ascii.stl", [](const TriangleMesh& m, const fs::path& f) { write_stl(m, f, false); }},
      {"cube_binary.stl", [](const TriangleMesh& m, const fs::path& f) { write_stl(m, f, true); }},
      {"cube.ply", [](const TriangleMesh& m, const fs::path& f) { write_ply(m, f); }},
      {"cube.off", [](const TriangleMesh& m, const fs::path& f) { write_off(m, f); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const fs::path file = dir.path() / c.file;
    c.write(cube, file);
    const TriangleMesh got = load_mesh(file, p);
    EXPECT_EQ(got.source, file.string());
    expect_placed_cube(got, p, Vec3::Zero());
  }
  // glTF and GLB, with a node translation that the loader applies before the placement.
  const Vec3 t(0, 0, 1);
  write_gltf(cube, dir.path() / "cube.gltf", t);
  write_glb(cube, dir.path() / "cube.glb", t);
  for (const char* f : {"cube.gltf", "cube.glb"}) {
    SCOPED_TRACE(f);
    expect_placed_cube(load_mesh(dir.path() / f, p), p, t);
  }
}

TEST(MeshLoader, BinaryStlReadsExactlyAsAssimpReadsIt) {
  // load_mesh reads a binary STL itself; snookie-mesh-import reads it through assimp. A mesh
  // with corners at -0 and +0, and coordinates that floats do not hold exactly, both read
  // raw and then placed and prepared alike.
  TempDir dir;
  TriangleMesh m = box_mesh(Vec3(0.3, 0.7, 1.1));
  for (Vec3& v : m.vertices) v += Vec3(0.1, -0.3, 0);
  m.vertices[0].z() = -0.0;
  const fs::path file = dir.path() / "box.STL";
  write_stl(m, file, true);
  MeshPlacement p;
  p.unit = 0.001;
  p.scale = Vec3(1, 2, 3);
  p.rotation = math::quat_from_rpy(0.3, -0.2, 0.1);
  p.position = Vec3(5, -1, 2);
  const TriangleMesh direct = load_mesh(file, p);
  const MeshLimits limits;
  TriangleMesh assimp = import_in_program(file.string(), limits, mesh_importer_program(),
                                          importer_arguments(file.string(), limits));
  assimp.source = file.string();
  assimp.name = file.filename().string();
  const Vec3 s = p.unit * p.scale;
  for (Vec3& v : assimp.vertices)
    v = p.position + p.rotation.toRotationMatrix() * s.cwiseProduct(v);
  prepare(assimp, limits);
  EXPECT_EQ(direct.source, file.string());
  EXPECT_EQ(direct.name, assimp.name);
  EXPECT_EQ(direct.closed, assimp.closed);
  EXPECT_TRUE(direct.closed);
  ASSERT_EQ(direct.vertices.size(), assimp.vertices.size());
  ASSERT_EQ(direct.triangles.size(), assimp.triangles.size());
  for (std::size_t i = 0; i < direct.vertices.size(); ++i) {
    EXPECT_EQ(std::memcmp(direct.vertices[i].data(), assimp.vertices[i].data(), sizeof(Vec3)), 0)
        << i;
  }
  EXPECT_EQ(direct.triangles, assimp.triangles);
}

// A glTF scene using one cube twice, once through a node that mirrors it (scale -1 or -2 in
// x): each copy keeps its outward faces, so the mesh is closed and both centres are inside.
// Before, the mirrored copy's faces pointed in: the two volumes cancelled (open, both centres
// "outside"), or the whole mesh was turned by the larger one, the other copy inside out.
TEST(MeshLoader, MirroringNodesKeepEachPartsFacesOutwards) {
  TempDir dir;
  const TriangleMesh cube = box_mesh(Vec3::Constant(0.5));
  std::string bin;
  for (const auto& t : cube.triangles) {
    for (const int i : t) {
      const auto u = static_cast<std::uint32_t>(i);
      bin.append(reinterpret_cast<const char*>(&u), sizeof u);
    }
  }
  const std::size_t index_bytes = bin.size();
  for (const Vec3& v : cube.vertices) {
    for (int k = 0; k < 3; ++k) {
      const auto f = static_cast<float>(v[k]);
      bin.append(reinterpret_cast<const char*>(&f), sizeof f);
    }
  }
  std::ofstream(dir.path() / "cube.bin", std::ios::binary) << bin;
  for (const double mirror : {-1.0, -2.0}) {
    SCOPED_TRACE(mirror);
    std::ostringstream gltf;
    gltf << R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0, 1]}],)"
         << R"("nodes": [{"mesh": 0, "translation": [-1, 0, 0]},)"
         << R"({"mesh": 0, "translation": [1.5, 0, 0], "scale": [)" << mirror << R"(, 1, 1]}],)"
         << R"("meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0}]}],)"
         << R"("buffers": [{"byteLength": )" << bin.size() << R"(, "uri": "cube.bin"}],)"
         << R"("bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": )" << index_bytes
         << "},"
         << R"({"buffer": 0, "byteOffset": )" << index_bytes << R"(, "byteLength": )"
         << bin.size() - index_bytes << "}],"
         << R"("accessors": [{"bufferView": 0, "componentType": 5125, "count": )"
         << 3 * cube.triangles.size()
         << R"(, "type": "SCALAR"}, {"bufferView": 1, "componentType": 5126, "count": )"
         << cube.vertices.size()
         << R"(, "type": "VEC3", "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5]}]})";
    std::ofstream(dir.path() / "cubes.gltf") << gltf.str();
    const auto mesh = std::make_shared<const TriangleMesh>(load_mesh(dir.path() / "cubes.gltf"));
    ASSERT_EQ(mesh->triangles.size(), 24U);
    ASSERT_TRUE(mesh->closed);
    const MeshQuery q(mesh);
    EXPECT_NEAR(q.nearest(Vec3(-1, 0, 0)).distance, -0.5, 1e-6);
    EXPECT_NEAR(q.nearest(Vec3(1.5, 0, 0)).distance, -0.5, 1e-6);
    EXPECT_NEAR(q.nearest(Vec3(0, 0, 0)).distance, 0.5, 1e-6);  // between the two
    EXPECT_NEAR(q.nearest(Vec3(1.5, 0, 0.75)).distance, 0.25, 1e-6);
  }
}

// A PLY whose header runs past 64 KiB (a long block of comments) loads: the check for a header
// without end_header (which makes assimp's reader loop) reads on until it finds the line. Before,
// only the first 64 KiB were searched and such a file was refused.
TEST(MeshLoader, APlyHeaderLongerThanSixtyFourKilobytesLoads) {
  const fs::path dir = fs::temp_directory_path() / "snookie_long_ply_header";
  fs::create_directories(dir);
  const fs::path file = dir / "long_header.ply";
  {
    std::ofstream out(file);
    out << "ply\nformat ascii 1.0\n";
    for (int i = 0; i < 3000; ++i)
      out << "comment a long header line, number " << i << ", to pass 64 KiB\n";
    out << "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        << "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        << "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  }
  ASSERT_GT(fs::file_size(file), 64U * 1024);
  const TriangleMesh m = load_mesh(file, {}, {});
  EXPECT_EQ(m.triangles.size(), 1U);
  fs::remove_all(dir);
}

TEST(MeshLoader, PolygonsAreTriangulated) {
  TempDir dir;
  // The cube as six quads.
  write_bytes(dir.path() / "quads.obj",
              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
              "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const TriangleMesh m = load_mesh(dir.path() / "quads.obj");
  EXPECT_EQ(m.triangles.size(), 12U);
  EXPECT_TRUE(m.closed);
  EXPECT_NEAR(signed_volume(m), 1, 1e-12);
}

// A file read once is not imported again while it is unchanged (a batch places one file in
// thousands of worlds): the second load is the same mesh, placed anew; a file changed since is
// read again.
TEST(MeshLoader, AnUnchangedFileIsImportedOnceAndAChangedOneAgain) {
  TempDir dir;
  const fs::path file = dir.path() / "shape.obj";
  write_bytes(file,
              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
              "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  const TriangleMesh first = load_mesh(file);
  MeshPlacement moved;
  moved.position = Vec3(5, 0, 0);
  moved.scale = Vec3(2, 2, 2);
  const TriangleMesh again = load_mesh(file), placed = load_mesh(file, moved);
  EXPECT_EQ(again.vertices, first.vertices);
  EXPECT_EQ(again.triangles, first.triangles);
  ASSERT_EQ(placed.vertices.size(), first.vertices.size());
  for (size_t i = 0; i < first.vertices.size(); ++i) {
    EXPECT_EQ(placed.vertices[i], Vec3(5, 0, 0) + 2 * first.vertices[i]);
  }
  EXPECT_NEAR(signed_volume(placed), 8, 1e-12);
  // A tetrahedron in its place: another size, another modification time.
  write_bytes(file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n");
  const TriangleMesh changed = load_mesh(file);
  EXPECT_EQ(changed.triangles.size(), 4U);
  EXPECT_NEAR(signed_volume(changed), 1.0 / 6, 1e-12);
}

// An importer that has not sent the whole mesh by the deadline is killed, and the file named.
// Any loop in assimp looks like this from outside; here a real 80k-triangle OBJ meets a 1 ms
// budget it cannot keep (the same file loads with the default budget).
TEST(MeshLoader, AnImporterPastItsTimeIsKilledAndTheFileNamed) {
  TempDir dir;
  const fs::path file = dir.path() / "big.obj";
  write_obj(icosphere(1.0, 6), file);
  MeshLimits limits;
  limits.import_timeout = 1e-3;
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)load_mesh(file, {}, limits);
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("big.obj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did not finish the file within 0.001 s"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_EQ(load_mesh(file).triangles.size(), 81920U);
}

// Found by the mesh fuzzer: a 26 kB PLY (a mutated pipe.ply whose face list reads a count of
// 868 383 corners) on which assimp asks for 7.6 GB at once and 11 GB in all before it fails,
// 45 s later. The importer's child may take only MeshLimits::import_memory more; past it the
// file is rejected at once, saying so. (Not in a sanitizer build, where no limit can be set and
// the file would take its 11 GB.)
TEST(MeshLoader, AnImporterPastItsMemoryIsStoppedAndTheFileNamed) {
  if (!import_memory_is_limited()) GTEST_SKIP() << "no address-space limit in a sanitizer build";
  const fs::path file =
      fs::path(SNOOKIE_TEST_DATA_DIR) / "malformed_meshes" / "ply_face_of_868383_corners.ply";
  MeshLimits limits;
  limits.import_memory = std::size_t{1} << 30;
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)load_mesh(file, {}, limits);
    ADD_FAILURE() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(std::string(e.what()).find("needed more than the 1024 MiB it may take for a file"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

// A fork copies only the calling thread, and a lock another thread holds at that moment stays
// held in the child. The C++ library's locale lock is one: it is taken whenever a stream or a
// std::locale is made while the global locale is not the classic one, and assimp makes streams
// as it reads. With the importer as a bare fork, loads from a program whose other threads were
// busy with streams hung until their deadline (16 of 42 in a trial of four loading threads);
// snookie-mesh-import is a fresh program.
TEST(MeshLoader, LoadsWhileOtherThreadsUseTheGlobalLocale) {
  TempDir dir;
  const fs::path file = dir.path() / "ball.obj";
  write_obj(icosphere(1.0, 2), file);
  const std::locale before =
      std::locale::global(std::locale(std::locale::classic(), new std::numpunct<char>));
  std::atomic<bool> stop{false};
  std::vector<std::thread> busy;
  for (int t = 0; t < 2; ++t) {
    busy.emplace_back([&stop] {
      while (!stop) std::locale();
    });
  }
  MeshLimits limits;
  limits.import_timeout = 10;
  int loaded = 0;
  std::string error;
  for (int i = 0; i < 40 && error.empty(); ++i) {
    try {
      loaded += load_mesh(file, {}, limits).triangles.size() == 320U;
    } catch (const Error& e) {
      error = e.what();
    }
  }
  stop = true;
  for (std::thread& t : busy) t.join();
  std::locale::global(before);
  EXPECT_EQ(loaded, 40) << error;
}

TEST(MeshLoader, UnitNames) {
  EXPECT_EQ(unit_length("m"), 1.0);
  EXPECT_EQ(unit_length("cm"), 0.01);
  EXPECT_EQ(unit_length("mm"), 0.001);
  EXPECT_FALSE(unit_length("inch").has_value());
}

// The malformed mesh corpus: `expected.txt` lists `file<TAB>fragment` lines.
struct MalformedMesh {
  std::string file, fragment;
};
void PrintTo(const MalformedMesh& m, std::ostream* os) { *os << m.file; }

std::vector<MalformedMesh> malformed_meshes() {
  std::vector<MalformedMesh> out;
  std::ifstream in(fs::path(SNOOKIE_TEST_DATA_DIR) / "malformed_meshes" / "expected.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    out.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return out;
}

class MalformedMeshFile : public testing::TestWithParam<MalformedMesh> {};

TEST_P(MalformedMeshFile, FailsNamingTheFile) {
  const fs::path file = fs::path(SNOOKIE_TEST_DATA_DIR) / "malformed_meshes" / GetParam().file;
  MeshLimits limits;
  limits.max_triangles = 1000;  // the corpus holds one file over this
  try {
    (void)load_mesh(file, {}, limits);
    FAIL() << file << " loaded without an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": ", 0), 0U) << e.what();
    EXPECT_NE(std::string(e.what()).find(GetParam().fragment), std::string::npos) << e.what();
    // And what the file should have been.
    EXPECT_NE(std::string(e.what()).find("; expected "), std::string::npos) << e.what();
  }
}

std::string mesh_test_name(const testing::TestParamInfo<MalformedMesh>& info) {
  std::string name = info.param.file;
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedMeshFile, testing::ValuesIn(malformed_meshes()),
                         mesh_test_name);

TEST(MalformedMeshCorpus, HasAtLeastTenFiles) { EXPECT_GE(malformed_meshes().size(), 10U); }

}  // namespace
}  // namespace snookie::mesh
