// The panel method's cost against its accuracy (Google Benchmark): a unit sphere moving along x
// at h = 1.25 from a wall, by rings (panels = 2 rings^2); the counter `error` is the largest
// error of the tangential surface velocity against the multipole solution [|V|].
#include <benchmark/benchmark.h>

#include "flow/panel_method.h"
#include "flow/sphere_wall.h"

namespace {

using snookie::math::Vec3;
namespace flow = snookie::flow;

void BM_PanelSphereNearAWall(benchmark::State& state) {
  const int rings = static_cast<int>(state.range(0));
  const std::vector<flow::SourcePanel> panels =
      flow::body_of_revolution(flow::sphere_profile(1, rings), 2 * rings);
  const double h = 1.25;
  const flow::WallPlane wall{Vec3(-h, 0, 0), Vec3::UnitX()};
  for (auto _ : state) {
    const flow::PanelSolution s(panels, Vec3::UnitX(), wall);
    benchmark::DoNotOptimize(s.sigma().data());
  }
  // Accuracy, outside the timing: world (x, y, z) is the solution's (z, x, y).
  const flow::PanelSolution s(panels, Vec3::UnitX(), wall);
  const flow::SphereWallSolution exact = flow::solve_sphere_wall(h, flow::WallMotion::kNormal);
  double worst = 0;
  for (size_t i = 0; i < panels.size(); ++i) {
    const Vec3 u = panels[i].centroid.normalized();
    const Vec3 l = flow::sphere_wall_velocity(exact, Vec3(u.y(), u.z(), u.x()));
    const Vec3 d = s.surface_velocity(static_cast<int>(i)) - Vec3(l.z(), l.x(), l.y());
    worst = std::max(worst, (d - d.dot(u) * u).norm());
  }
  state.counters["panels"] = static_cast<double>(panels.size());
  state.counters["error"] = worst;
}
BENCHMARK(BM_PanelSphereNearAWall)
    ->Arg(9)
    ->Arg(15)
    ->Arg(21)
    ->Arg(27)
    ->ArgName("rings")
    ->Unit(benchmark::kMillisecond);

}  // namespace
