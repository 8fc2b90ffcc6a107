// Nearest-surface queries on triangle meshes against the triangle count, the tree against
// trying every triangle, and the load time of a million-triangle mesh.
//
// Targets: <= 2 µs per query at 100k triangles, >= 500x faster than brute force there; a
// 1M-triangle binary STL loads (parse, weld, classify) in under 2 s.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "mesh/mesh_loader.h"
#include "mesh/mesh_query.h"
#include "mesh/triangle_mesh.h"
#include "tests/support/mesh_reference.h"
#include "tests/support/mesh_writer.h"
#include "tests/support/shapes.h"

namespace {

using snookie::math::Vec3;
using snookie::mesh::TriangleMesh;

// A closed lumpy sphere of radius about 1 m from `rings` x 2·rings quads: 4·rings·(rings - 1)
// triangles (960, 9800, 99 224, 998 000 for rings 16, 50, 158, 500).
double lumpy_radius(double th, double ph) {
  return 1 + 0.15 * std::sin(3 * th) * std::cos(5 * ph) + 0.05 * std::sin(11 * ph);
}
TriangleMesh lumpy_sphere(int rings) {
  TriangleMesh m;
  const int seg = 2 * rings;
  const double pi = std::numbers::pi;
  const auto radius = lumpy_radius;
  m.vertices.emplace_back(0, 0, radius(0, 0));
  for (int i = 1; i < rings; ++i) {
    const double th = pi * i / rings;
    for (int j = 0; j < seg; ++j) {
      const double ph = 2 * pi * j / seg, r = radius(th, ph);
      m.vertices.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph),
                              r * std::cos(th));
    }
  }
  m.vertices.emplace_back(0, 0, -radius(pi, 0));
  auto at = [&](int i, int j) { return 1 + (i - 1) * seg + (j % seg); };
  const int south = static_cast<int>(m.vertices.size()) - 1;
  for (int j = 0; j < seg; ++j) {
    m.triangles.push_back({0, at(1, j), at(1, j + 1)});
    m.triangles.push_back({south, at(rings - 1, j + 1), at(rings - 1, j)});
  }
  for (int i = 1; i + 1 < rings; ++i) {
    for (int j = 0; j < seg; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  snookie::mesh::prepare(m);
  return m;
}

int rings_for(int64_t triangles) {
  static const std::map<int64_t, int> rings = {
      {1000, 16}, {10000, 50}, {100000, 158}, {1000000, 500}};
  return rings.at(triangles);
}

const snookie::mesh::MeshQuery& query_for(int64_t triangles) {
  static std::map<int64_t, std::unique_ptr<snookie::mesh::MeshQuery>> cache;
  auto& q = cache[triangles];
  if (!q) {
    q = std::make_unique<snookie::mesh::MeshQuery>(
        std::make_shared<const TriangleMesh>(lumpy_sphere(rings_for(triangles))));
  }
  return *q;
}

// Points in the mesh's box grown by a third: about an eighth inside, the rest outside, most
// of them 0.4 m or more from the surface. The hard case for the tree: far from a curved
// surface (or deep inside it) the ball that must be searched holds many triangles.
std::vector<Vec3> query_points(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  std::vector<Vec3> p(n);
  for (Vec3& x : p) x = Vec3(u(rng), u(rng), u(rng));
  return p;
}

// Queries cycling through `points`, cold (no warm start).
void query_each(benchmark::State& state, const snookie::mesh::MeshQuery& q,
                const std::vector<Vec3>& points) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q.nearest(points[i++ % points.size()]));
  }
}

void BM_MeshQueryTree(benchmark::State& state) {
  const snookie::mesh::MeshQuery& q = query_for(state.range(0));
  query_each(state, q, query_points(4096));
  state.counters["triangles"] = static_cast<double>(q.mesh().triangles.size());
}
BENCHMARK(BM_MeshQueryTree)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000);

// The same points split by side: outside the mesh (where a vehicle is), and inside it. Deep
// inside a near-sphere every triangle is about equally far (its medial axis is near the
// centre), so an exact query there must test thousands of them; the inside eighth dominates
// the mean of BM_MeshQueryTree.
void query_by_side(benchmark::State& state, bool inside) {
  const snookie::mesh::MeshQuery& q = query_for(state.range(0));
  std::vector<Vec3> points;
  for (const Vec3& p : query_points(4 * 4096)) {
    if ((q.nearest(p).distance < 0) == inside) points.push_back(p);
  }
  query_each(state, q, points);
}
void BM_MeshQueryTreeOutside(benchmark::State& state) { query_by_side(state, false); }
void BM_MeshQueryTreeInside(benchmark::State& state) { query_by_side(state, true); }
BENCHMARK(BM_MeshQueryTreeOutside)->Arg(1000)->Arg(100000)->Arg(1000000);
BENCHMARK(BM_MeshQueryTreeInside)->Arg(1000)->Arg(100000)->Arg(1000000);

// Points within 0.2 m of the surface on either side, in random order and without a hint: a
// vehicle near an obstacle, queried cold.
std::vector<Vec3> near_surface_points(std::size_t n) {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> u(-1, 1), offset(-0.2, 0.2), turn(0, 2 * std::numbers::pi);
  std::vector<Vec3> p(n);
  for (Vec3& x : p) {
    const double cos_th = u(rng), th = std::acos(cos_th), ph = turn(rng);
    const double r = lumpy_radius(th, ph) + offset(rng);
    x = r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), cos_th);
  }
  return p;
}

void BM_MeshQueryTreeNearSurface(benchmark::State& state) {
  const snookie::mesh::MeshQuery& q = query_for(state.range(0));
  query_each(state, q, near_surface_points(4096));
}
BENCHMARK(BM_MeshQueryTreeNearSurface)->Arg(1000)->Arg(100000)->Arg(1000000);

// A point moving along a path near the surface (as the nose does), warm-started from the last
// answer.
void BM_MeshQueryTreeMovingPoint(benchmark::State& state) {
  const snookie::mesh::MeshQuery& q = query_for(state.range(0));
  int hint = -1;
  double t = 0;
  for (auto _ : state) {
    t += 1e-4;
    const Vec3 p(1.4 * std::cos(t), 1.4 * std::sin(t), 0.3 * std::sin(3 * t));
    const snookie::mesh::NearestPoint r = q.nearest(p, hint);
    hint = r.triangle;
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_MeshQueryTreeMovingPoint)->Arg(1000)->Arg(100000)->Arg(1000000);

// The hull's clearance query: the least distance from a segment of the hull's axis length
// (0.49 m), centred within 0.2 m of the surface in a random direction, cold; and a hull
// moving along the path of BM_MeshQueryTreeMovingPoint, its axis along the path, warm-started.
void BM_MeshSegmentQueryNearSurface(benchmark::State& state) {
  const snookie::mesh::MeshQuery& q = query_for(state.range(0));
  std::mt19937_64 rng(44);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::array<Vec3, 2>> segments;
  for (const Vec3& mid : near_surface_points(4096)) {
    const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
    segments.push_back({mid - 0.245 * dir, mid + 0.245 * dir});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = segments[i++ % segments.size()];
    benchmark::DoNotOptimize(q.nearest_to_segment(s[0], s[1]));
  }
}
BENCHMARK(BM_MeshSegmentQueryNearSurface)->Arg(1000)->Arg(100000)->Arg(1000000);

void BM_MeshSegmentQueryMovingHull(benchmark::State& state) {
  const snookie::mesh::MeshQuery& q = query_for(state.range(0));
  int hint = -1;
  double t = 0;
  auto at = [](double s) {
    return Vec3(1.4 * std::cos(s), 1.4 * std::sin(s), 0.3 * std::sin(3 * s));
  };
  for (auto _ : state) {
    t += 1e-4;
    const Vec3 mid = at(t), dir = (at(t + 1e-3) - at(t - 1e-3)).normalized();
    const auto r = q.nearest_to_segment(mid - 0.245 * dir, mid + 0.245 * dir, hint);
    hint = r.surface.triangle;
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_MeshSegmentQueryMovingHull)->Arg(1000)->Arg(100000)->Arg(1000000);

// Every triangle's nearest point, the smallest distance kept: the cheapest brute force (no
// sign).
void BM_MeshQueryBruteForce(benchmark::State& state) {
  const TriangleMesh& m = query_for(state.range(0)).mesh();
  const std::vector<Vec3> points = query_points(4096);
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec3& p = points[i++ & 4095];
    const double best = snookie::mesh::smallest_distance2_brute_force(m, p);
    benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(BM_MeshQueryBruteForce)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMicrosecond);

// Building the tree and pseudo-normals for a loaded mesh.
void BM_MeshTreeBuild(benchmark::State& state) {
  const auto mesh = std::make_shared<const TriangleMesh>(lumpy_sphere(rings_for(state.range(0))));
  std::size_t bytes = 0;
  for (auto _ : state) {
    snookie::mesh::MeshQuery q(mesh);
    bytes = q.memory_bytes();
    benchmark::DoNotOptimize(q.node_count());
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_MeshTreeBuild)
    ->Arg(100000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// Loading a 1M-triangle binary STL: reading it (directly, not through assimp), welding the 3M
// corners, dropping degenerate triangles and classifying closedness.
void BM_LoadBinaryStl(benchmark::State& state) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("snookie_bench_" + std::to_string(state.range(0)) + ".stl");
  snookie::mesh::write_stl(lumpy_sphere(rings_for(state.range(0))), file, /*binary=*/true);
  std::size_t n = 0;
  for (auto _ : state) {
    const TriangleMesh m = snookie::mesh::load_mesh(file);
    n = m.triangles.size();
    benchmark::DoNotOptimize(m.closed);
  }
  state.counters["triangles"] = static_cast<double>(n);
  std::filesystem::remove(file);
}
BENCHMARK(BM_LoadBinaryStl)->Arg(1000000)->Unit(benchmark::kMillisecond)->Iterations(3);

// Appends `part` moved by `at`.
void append(TriangleMesh& to, const TriangleMesh& part, const snookie::math::Vec3& at) {
  const int base = static_cast<int>(to.vertices.size());
  for (const auto& v : part.vertices) to.vertices.push_back(v + at);
  for (const auto& t : part.triangles)
    to.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

// Classifying a mesh of many parts (orienting each by how many others hold it): a cloud of
// n³ cubes of 12 triangles (n = 46: 97 336 parts, 1.17M triangles), or n³ small balls of 320
// triangles inside a ball of 81 920 (which holds them all).
void BM_ClassifyCloudOfCubes(benchmark::State& state) {
  TriangleMesh m;
  const int n = static_cast<int>(state.range(0));
  const TriangleMesh cube = snookie::mesh::box_mesh(snookie::math::Vec3::Constant(0.1));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) append(m, cube, snookie::math::Vec3(i, j, k));
    }
  }
  for (auto _ : state) {
    TriangleMesh copy = m;
    snookie::mesh::classify(copy);
    benchmark::DoNotOptimize(copy.closed);
  }
  state.counters["parts"] = n * n * n;
}
BENCHMARK(BM_ClassifyCloudOfCubes)->Arg(22)->Arg(46)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ClassifyBallsInABall(benchmark::State& state) {
  TriangleMesh m = snookie::mesh::icosphere(100, 6);
  const int n = static_cast<int>(state.range(0));
  const TriangleMesh ball = snookie::mesh::icosphere(0.5, 2);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k)
        append(m, ball, snookie::math::Vec3(i - n / 2, j - n / 2, k - n / 2) * 3);
    }
  }
  for (auto _ : state) {
    TriangleMesh copy = m;
    snookie::mesh::classify(copy);
    benchmark::DoNotOptimize(copy.closed);
  }
  state.counters["parts"] = n * n * n + 1;
}
BENCHMARK(BM_ClassifyBallsInABall)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(3);

// Classifying a flat disc of n sectors and building its query: its two centres each have n
// triangles, whose edges are looked up by a search among the centre's (a scan made this
// quadratic: the build alone took 5.4 s at n = 40 000).
void BM_ClassifyAndBuildDisc(benchmark::State& state) {
  const TriangleMesh m = snookie::mesh::cylinder_mesh(1.0, 0.05, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto copy = std::make_shared<TriangleMesh>(m);
    snookie::mesh::classify(*copy);
    snookie::mesh::MeshQuery q(copy);
    benchmark::DoNotOptimize(q.node_count());
  }
}
BENCHMARK(BM_ClassifyAndBuildDisc)->Arg(40000)->Unit(benchmark::kMillisecond)->Iterations(3);

// Loading an OBJ (assets/boulder.obj's size: 5 120 triangles) through assimp in the importer's
// program, snookie-mesh-import: starting it, its parse, and the mesh's preparation.
void BM_LoadObjThroughTheImporter(benchmark::State& state) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "snookie_bench_ball.obj";
  snookie::mesh::write_obj(snookie::mesh::icosphere(1.0, 4), file);
  for (auto _ : state) {
    const TriangleMesh m = snookie::mesh::load_mesh(file);
    benchmark::DoNotOptimize(m.closed);
  }
  std::filesystem::remove(file);
}
BENCHMARK(BM_LoadObjThroughTheImporter)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
