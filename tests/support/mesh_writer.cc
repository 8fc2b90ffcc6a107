#include "tests/support/mesh_writer.h"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace snookie::mesh {
namespace {

using math::Vec3;

std::ofstream open(const std::filesystem::path& file, bool binary = false) {
  std::ofstream out(file, binary ? std::ios::binary : std::ios::out);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return out;
}

void check(const std::ofstream& out, const std::filesystem::path& file) {
  if (!out) throw std::runtime_error("error while writing " + file.string());
}

const Vec3& corner(const TriangleMesh& m, const std::array<int, 3>& t, int k) {
  return m.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
}

Vec3 face_normal(const TriangleMesh& m, const std::array<int, 3>& t) {
  const Vec3 n = (corner(m, t, 1) - corner(m, t, 0)).cross(corner(m, t, 2) - corner(m, t, 0));
  return n.squaredNorm() > 0 ? Vec3(n.normalized()) : Vec3::Zero();
}

void put_float(std::string& buf, double v) {
  const auto f = static_cast<float>(v);
  char b[4];
  std::memcpy(b, &f, 4);
  buf.append(b, 4);
}

}  // namespace

void write_obj(const TriangleMesh& mesh, const std::filesystem::path& file) {
  std::ofstream out = open(file);
  out << "# " << (mesh.name.empty() ? "mesh" : mesh.name) << "\n";
  for (const Vec3& v : mesh.vertices)
    out << fmt::format("v {:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
  for (const auto& t : mesh.triangles)
    out << fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
  check(out, file);
}

void write_stl(const TriangleMesh& mesh, const std::filesystem::path& file, bool binary) {
  if (binary) {
    std::string buf(80, ' ');
    const std::string title = mesh.name.empty() ? "mesh" : mesh.name;
    buf.replace(0, std::min<std::size_t>(title.size(), 80), title.substr(0, 80));
    const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
    char count[4];
    std::memcpy(count, &n, 4);
    buf.append(count, 4);
    buf.reserve(buf.size() + 50 * mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
      const Vec3 nn = face_normal(mesh, t);
      for (int i = 0; i < 3; ++i) put_float(buf, nn[i]);
      for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 3; ++i) put_float(buf, corner(mesh, t, k)[i]);
      }
      buf.append(2, '\0');  // attribute byte count
    }
    std::ofstream out = open(file, true);
    out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    check(out, file);
    return;
  }
  std::ofstream out = open(file);
  const std::string name = mesh.name.empty() ? "mesh" : mesh.name;
  out << "solid " << name << "\n";
  for (const auto& t : mesh.triangles) {
    const Vec3 nn = face_normal(mesh, t);
    out << fmt::format("  facet normal {:.17g} {:.17g} {:.17g}\n    outer loop\n", nn.x(), nn.y(),
                       nn.z());
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = corner(mesh, t, k);
      out << fmt::format("      vertex {:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  check(out, file);
}

void write_ply(const TriangleMesh& mesh, const std::filesystem::path& file) {
  std::ofstream out = open(file);
  out << "ply\nformat ascii 1.0\ncomment " << (mesh.name.empty() ? "mesh" : mesh.name) << "\n"
      << "element vertex " << mesh.vertices.size() << "\nproperty double x\nproperty double y\n"
      << "property double z\nelement face " << mesh.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : mesh.vertices)
    out << fmt::format("{:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
  for (const auto& t : mesh.triangles) out << fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  check(out, file);
}

void write_off(const TriangleMesh& mesh, const std::filesystem::path& file) {
  std::ofstream out = open(file);
  out << "OFF\n" << mesh.vertices.size() << " " << mesh.triangles.size() << " 0\n";
  for (const Vec3& v : mesh.vertices)
    out << fmt::format("{:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
  for (const auto& t : mesh.triangles) out << fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  check(out, file);
}

}  // namespace snookie::mesh
