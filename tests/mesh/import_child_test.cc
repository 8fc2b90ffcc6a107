// The child-process import on its own, with importers written here instead of assimp: what the
// importer streams arrives exactly, in any number of chunks; its errors, its crash and its
// overrun each become an InputError naming the file.
#include "mesh/import_child.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <functional>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include "world/input_error.h"

namespace snookie::mesh {
namespace {

// The message of the InputError that importing with `import` raises, or "" when none.
std::string failure(const std::function<void(MeshStreamWriter&)>& import, const MeshLimits& limits) {
  try {
    (void)import_in_child("dir/rock.obj", limits, import);
  } catch (const world::InputError& e) {
    return e.what();
  }
  return "";
}
std::string failure(const std::function<void(MeshStreamWriter&)>& import, double timeout = 120) {
  MeshLimits limits;
  limits.import_timeout = timeout;
  return failure(import, limits);
}

TEST(ImportChild, WhatTheImporterStreamsArrivesExactlyAcrossManyChunks) {
  // 200 000 vertices and 150 000 triangles: several chunks of each, in two meshes.
  constexpr int kVertices = 200'000, kTriangles = 150'000;
  auto x = [](int i) { return static_cast<float>(i) * 0.1f + 1e-7f * static_cast<float>(i % 7); };
  const TriangleMesh got = import_in_child("dir/rock.obj", MeshLimits{}, [&](MeshStreamWriter& out) {
    for (int part = 0; part < 2; ++part) {
      out.begin_mesh(kVertices / 2);
      for (int i = part * kVertices / 2; i < (part + 1) * kVertices / 2; ++i) out.vertex(x(i), -x(i), 2 * x(i));
      for (int t = part * kTriangles / 2; t < (part + 1) * kTriangles / 2; ++t) out.triangle({t, t + 1, t + 2});
    }
  });
  ASSERT_EQ(got.vertices.size(), static_cast<std::size_t>(kVertices));
  ASSERT_EQ(got.triangles.size(), static_cast<std::size_t>(kTriangles));
  for (int i = 0; i < kVertices; ++i) {
    ASSERT_EQ(got.vertices[static_cast<std::size_t>(i)], math::Vec3(x(i), -x(i), 2 * x(i))) << i;
  }
  for (int t = 0; t < kTriangles; ++t) {
    ASSERT_EQ(got.triangles[static_cast<std::size_t>(t)], (std::array<int, 3>{t, t + 1, t + 2})) << t;
  }
}

TEST(ImportChild, AnImportErrorIsReportedAsItIsAfterTheFile) {
  const std::string m = failure([](MeshStreamWriter&) { throw ImportError("vertex 3 is (nan, 0, 0); expected finite coordinates"); });
  EXPECT_NE(m.find("dir/rock.obj"), std::string::npos) << m;
  EXPECT_NE(m.find("vertex 3 is (nan, 0, 0); expected finite coordinates"), std::string::npos) << m;
  const std::string other = failure([](MeshStreamWriter&) { throw std::runtime_error("bad header"); });
  EXPECT_NE(other.find("cannot read the mesh: bad header"), std::string::npos) << other;
}

// The child may grow by MeshLimits::import_memory beyond what it inherits: an importer that
// asks for more is stopped with that said, whether it lets the failure escape or swallows it
// and reports something else; one that stays within it, with the parent's memory inherited
// on top, imports as usual.
volatile char sink;  // what the importers below read, so that their memory is really asked for
TEST(ImportChild, AnImporterPastItsMemoryIsStoppedSayingSo) {
  if (!import_memory_is_limited()) GTEST_SKIP() << "no address-space limit in a sanitizer build";
  MeshLimits limits;
  limits.import_memory = std::size_t{256} << 20;
  const std::string escaped = failure([](MeshStreamWriter&) {
    std::vector<char> huge(std::size_t{2} << 30, 1);
    sink = huge.back();
  }, limits);
  EXPECT_NE(escaped.find("needed more than the 256 MiB it may take for a file"), std::string::npos) << escaped;
  const std::string swallowed = failure([](MeshStreamWriter&) {
    try {
      std::vector<char> huge(std::size_t{2} << 30, 1);
      sink = huge.back();
    } catch (const std::bad_alloc&) {
      throw ImportError("the file is corrupted");
    }
  }, limits);
  EXPECT_NE(swallowed.find("needed more than the 256 MiB"), std::string::npos) << swallowed;
  // 400 MB held by the parent are the child's too, but not counted against it.
  std::vector<char> held(std::size_t{400} << 20, 1);
  const TriangleMesh m = import_in_child("dir/rock.obj", limits, [](MeshStreamWriter& out) {
    std::vector<char> some(std::size_t{100} << 20, 1);
    sink = some.back();
    out.begin_mesh(3);
    for (int i = 0; i < 3; ++i) out.vertex(static_cast<float>(i == 1), static_cast<float>(i == 2), 0);
    out.triangle({0, 1, 2});
  });
  EXPECT_EQ(m.triangles.size(), 1U);
  EXPECT_EQ(held[12345], 1);
}

TEST(ImportChild, AnImporterThatCrashesIsNamedWithItsSignal) {
  const std::string m = failure([](MeshStreamWriter& out) {
    out.begin_mesh(3);
    out.vertex(0, 0, 0);
    std::abort();
  });
  EXPECT_NE(m.find("dir/rock.obj"), std::string::npos) << m;
  EXPECT_NE(m.find("killed by signal " + std::to_string(SIGABRT) + " (SIGABRT)"), std::string::npos) << m;
  const std::string exits = failure([](MeshStreamWriter&) { std::_Exit(7); });
  EXPECT_NE(exits.find("exit status 7"), std::string::npos) << exits;
}

// The parent stops waiting at the deadline (and kills the child, which would sleep on).
TEST(ImportChild, AnImporterPastItsDeadlineIsKilled) {
  const std::string m = failure([](MeshStreamWriter&) { std::this_thread::sleep_for(std::chrono::seconds(60)); }, 0.2);
  EXPECT_NE(m.find("dir/rock.obj"), std::string::npos) << m;
  EXPECT_NE(m.find("did not finish the file within 0.2 s"), std::string::npos) << m;
}

}  // namespace
}  // namespace snookie::mesh
