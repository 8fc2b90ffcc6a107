// The child-process import on its own, with importers written here instead of assimp: what the
// importer streams arrives exactly, in any number of chunks; its errors, its crash and its
// overrun each become an Error naming the file.
#include "mesh/import_child.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <functional>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include "snookie/error.h"
#include "tests/support/fork_import.h"

namespace snookie::mesh {
namespace {

// The message of the Error that importing with `import` raises, or "" when none.
std::string failure(const std::function<void(MeshStreamWriter&)>& import,
                    const MeshLimits& limits) {
  try {
    (void)import_in_child("dir/rock.obj", limits, import);
  } catch (const Error& e) {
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
  const TriangleMesh got =
      import_in_child("dir/rock.obj", MeshLimits{}, [&](MeshStreamWriter& out) {
        for (int part = 0; part < 2; ++part) {
          out.begin_mesh(kVertices / 2);
          for (int i = part * kVertices / 2; i < (part + 1) * kVertices / 2; ++i)
            out.vertex(x(i), -x(i), 2 * x(i));
          for (int t = part * kTriangles / 2; t < (part + 1) * kTriangles / 2; ++t)
            out.triangle({t, t + 1, t + 2});
        }
      });
  ASSERT_EQ(got.vertices.size(), static_cast<std::size_t>(kVertices));
  ASSERT_EQ(got.triangles.size(), static_cast<std::size_t>(kTriangles));
  for (int i = 0; i < kVertices; ++i) {
    ASSERT_EQ(got.vertices[static_cast<std::size_t>(i)], math::Vec3(x(i), -x(i), 2 * x(i))) << i;
  }
  for (int t = 0; t < kTriangles; ++t) {
    ASSERT_EQ(got.triangles[static_cast<std::size_t>(t)], (std::array<int, 3>{t, t + 1, t + 2}))
        << t;
  }
}

TEST(ImportChild, AnImportErrorIsReportedAsItIsAfterTheFile) {
  const std::string m = failure([](MeshStreamWriter&) {
    throw ImportError("vertex 3 is (nan, 0, 0); expected finite coordinates");
  });
  EXPECT_NE(m.find("dir/rock.obj"), std::string::npos) << m;
  EXPECT_NE(m.find("vertex 3 is (nan, 0, 0); expected finite coordinates"), std::string::npos) << m;
  const std::string other =
      failure([](MeshStreamWriter&) { throw std::runtime_error("bad header"); });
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
  const std::string escaped = failure(
      [](MeshStreamWriter&) {
        std::vector<char> huge(std::size_t{2} << 30, 1);
        sink = huge.back();
      },
      limits);
  EXPECT_NE(escaped.find("needed more than the 256 MiB it may take for a file"), std::string::npos)
      << escaped;
  const std::string swallowed = failure(
      [](MeshStreamWriter&) {
        try {
          std::vector<char> huge(std::size_t{2} << 30, 1);
          sink = huge.back();
        } catch (const std::bad_alloc&) {
          throw ImportError("the file is corrupted");
        }
      },
      limits);
  EXPECT_NE(swallowed.find("needed more than the 256 MiB"), std::string::npos) << swallowed;
  // 400 MB held by the parent are the child's too, but not counted against it.
  std::vector<char> held(std::size_t{400} << 20, 1);
  const TriangleMesh m = import_in_child("dir/rock.obj", limits, [](MeshStreamWriter& out) {
    std::vector<char> some(std::size_t{100} << 20, 1);
    sink = some.back();
    out.begin_mesh(3);
    for (int i = 0; i < 3; ++i)
      out.vertex(static_cast<float>(i == 1), static_cast<float>(i == 2), 0);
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
  EXPECT_NE(m.find("killed by signal " + std::to_string(SIGABRT) + " (SIGABRT)"), std::string::npos)
      << m;
  const std::string exits = failure([](MeshStreamWriter&) { std::_Exit(7); });
  EXPECT_NE(exits.find("exit status 7"), std::string::npos) << exits;
}

// The parent stops waiting at the deadline (and kills the child, which would sleep on).
TEST(ImportChild, AnImporterPastItsDeadlineIsKilled) {
  const std::string m = failure(
      [](MeshStreamWriter&) { std::this_thread::sleep_for(std::chrono::seconds(60)); }, 0.2);
  EXPECT_NE(m.find("dir/rock.obj"), std::string::npos) << m;
  EXPECT_NE(m.find("did not finish the file within 0.2 s"), std::string::npos) << m;
}

// The message of the Error that starting `program` with `args` as the importer raises.
std::string program_failure(const std::string& program, const std::vector<std::string>& args,
                            double timeout = 120) {
  MeshLimits limits;
  limits.import_timeout = timeout;
  try {
    (void)import_in_program("dir/rock.obj", limits, program, args);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The same outcomes when the child is a program of its own, as snookie-mesh-import is (here
// shell commands): its crash, its failure, its overrun, its silence, and a program that cannot
// be started each name the file. A signal this process ignores is at its default in the child,
// so that it can still end it.
TEST(ImportChild, AnImportingProgramsCrashFailureOverrunAndAbsenceNameTheFile) {
  const std::string crash = program_failure("/bin/sh", {"-c", "kill -SEGV $$"});
  EXPECT_NE(crash.find("dir/rock.obj"), std::string::npos) << crash;
  EXPECT_NE(crash.find("killed by signal " + std::to_string(SIGSEGV) + " (SIGSEGV)"),
            std::string::npos)
      << crash;
  const std::string exits = program_failure("/bin/sh", {"-c", "exit 7"});
  EXPECT_NE(exits.find("exit status 7"), std::string::npos) << exits;
  const std::string silent = program_failure("/bin/sh", {"-c", "true"});
  EXPECT_NE(silent.find("ended without sending the mesh"), std::string::npos) << silent;
  const auto start = std::chrono::steady_clock::now();
  const std::string late = program_failure("/bin/sh", {"-c", "exec sleep 60"}, 0.2);
  EXPECT_NE(late.find("did not finish the file within 0.2 s"), std::string::npos) << late;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  const std::string absent = program_failure("/nonexistent/snookie-mesh-import", {});
  EXPECT_NE(absent.find("dir/rock.obj"), std::string::npos) << absent;
  EXPECT_NE(
      absent.find("cannot start the mesh importer /nonexistent/snookie-mesh-import: No such file"),
      std::string::npos)
      << absent;

  const auto previous = std::signal(SIGUSR1, SIG_IGN);
  const std::string ignored = program_failure("/bin/sh", {"-c", "kill -USR1 $$"});
  std::signal(SIGUSR1, previous);
  EXPECT_NE(ignored.find("killed by signal " + std::to_string(SIGUSR1) + " (SIGUSR1)"),
            std::string::npos)
      << ignored;
}

// What import_in_program passes snookie-mesh-import reads back to the same file and limits;
// arguments of another version, or malformed, read as nothing.
TEST(ImportChild, TheImportersArgumentsCarryTheFileAndLimitsExactly) {
  MeshLimits limits;
  limits.max_triangles = 123'456'789;
  limits.max_coordinate = std::nextafter(0.1, 1.0);
  limits.import_memory = (std::size_t{6} << 30) + 1;
  const std::string file = "dir with spaces/rock 'one'.obj";
  std::vector<std::string> args = importer_arguments(file, limits);
  auto parse = [](std::vector<std::string> a) {
    a.insert(a.begin(), "snookie-mesh-import");
    std::vector<const char*> argv;
    for (const std::string& x : a) argv.push_back(x.c_str());
    return parse_importer_arguments(static_cast<int>(argv.size()), argv.data());
  };
  const auto got = parse(args);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->file, file);
  EXPECT_EQ(got->limits.max_triangles, limits.max_triangles);
  EXPECT_EQ(got->limits.max_coordinate, limits.max_coordinate);
  EXPECT_EQ(got->limits.import_memory, limits.import_memory);

  auto changed = [&](std::size_t i, const std::string& to) {
    std::vector<std::string> a = args;
    a.at(i) = to;
    return parse(a);
  };
  EXPECT_FALSE(changed(0, "snookie-mesh-import/0"));
  EXPECT_FALSE(changed(1, "12x"));
  EXPECT_FALSE(changed(1, "-1"));
  EXPECT_FALSE(changed(2, "1e9m"));
  EXPECT_FALSE(changed(3, ""));
  EXPECT_FALSE(parse({args.begin(), args.end() - 1}));
}

// The build lays snookie-mesh-import out where the library finds it, and run by hand with
// anything but its arguments it says what it is and exits 2, writing nothing to its output.
TEST(ImportChild, TheBuildsImporterIsFoundAndRefusesForeignArguments) {
  const std::string& program = mesh_importer_program();
  ASSERT_FALSE(program.empty());
  EXPECT_NE(program.find("snookie-mesh-import"), std::string::npos) << program;
  const std::string cmd = "'" + program + "' --help 2>/dev/null | wc -c | grep -qx 0";
  const int status = std::system(("'" + program + "' --help >/dev/null 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

}  // namespace
}  // namespace snookie::mesh
