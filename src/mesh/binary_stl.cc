#include "mesh/binary_stl.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "mesh/fd_io.h"
#include "mesh/huge_pages.h"
#include "snookie/error.h"

namespace snookie::mesh {
namespace {

constexpr std::size_t kHeader = 84;  // 80 bytes of text, then the count
constexpr std::size_t kRecord = 50;  // normal, three corners, attribute byte count
// Triangles read per system call: large enough that the calls cost nothing, small enough that
// the buffer stays in cache while its corners are converted.
constexpr std::size_t kChunk = 1 << 14;

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& message) {
  throw Error(file.string(), 0, 0, "", message);
}

class File {
 public:
  explicit File(const std::filesystem::path& path)
      : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {}
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File() {
    if (fd_ >= 0) ::close(fd_);
  }
  int fd() const { return fd_; }

 private:
  int fd_;
};

float float_at(const unsigned char* p) {
  float f;
  std::memcpy(&f, p, sizeof f);
  return f;
}

}  // namespace

std::optional<TriangleMesh> read_binary_stl(const std::filesystem::path& file,
                                            const MeshLimits& limits) {
  // The format is little-endian; elsewhere assimp, which swaps bytes, reads it.
  if constexpr (std::endian::native != std::endian::little) return std::nullopt;
  const File in(file);
  struct stat st {};
  if (in.fd() < 0 || ::fstat(in.fd(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  const auto size = static_cast<std::uint64_t>(st.st_size);
  unsigned char header[kHeader];
  if (size < kHeader || !read_all(in.fd(), header, kHeader)) return std::nullopt;
  std::uint32_t count;
  std::memcpy(&count, header + 80, sizeof count);
  if (count == 0 || size != kHeader + kRecord * static_cast<std::uint64_t>(count))
    return std::nullopt;
  // Corner indices are ints; a count past that is far over any limit, and assimp says so.
  if (3 * static_cast<std::uint64_t>(count) >
      static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
    return std::nullopt;
  }
  if (count > limits.max_triangles) {
    fail(file, fmt::format("the mesh has more than {} triangles; expected at most that many",
                           limits.max_triangles));
  }

  TriangleMesh mesh;
  reserve_huge(mesh.vertices, 3 * static_cast<std::size_t>(count));
  reserve_huge(mesh.triangles, count);
  mesh.vertices.resize(3 * static_cast<std::size_t>(count));
  mesh.triangles.resize(count);
  std::vector<unsigned char> buffer(kRecord * std::min<std::size_t>(kChunk, count));
  for (std::size_t first = 0; first < count; first += kChunk) {
    const std::size_t n = std::min<std::size_t>(kChunk, count - first);
    if (!read_all(in.fd(), buffer.data(), n * kRecord)) {
      fail(file,
           fmt::format("cannot read the mesh: the file ended or failed to read at triangle {}",
                       first));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned char* record = buffer.data() + i * kRecord + 12;  // past the normal
      const std::size_t t = first + i;
      for (std::size_t k = 0; k < 3; ++k) {
        const float x = float_at(record + 12 * k), y = float_at(record + 12 * k + 4),
                    z = float_at(record + 12 * k + 8);
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
          fail(file, fmt::format("vertex {} is ({}, {}, {}); expected finite coordinates",
                                 3 * t + k, x, y, z));
        }
        mesh.vertices[3 * t + k] = math::Vec3(x, y, z);
      }
      const int v = static_cast<int>(3 * t);
      mesh.triangles[t] = {v, v + 1, v + 2};
    }
  }
  return mesh;
}

}  // namespace snookie::mesh
