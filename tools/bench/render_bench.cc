// Rendering speed (Google Benchmark): frames per second at 1280×720 with 4× multisampling for
// the Fig. 9 scene and for a 100k-triangle scene, and the wall time to render and encode the
// video of a 60 s run at 30 fps.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "io/run_files.h"
#include "render/backend.h"
#include "render/dashboard.h"
#include "render/run_record.h"
#include "render/video.h"
#include "render/views.h"
#include "sim/step.h"
#include "world/world_file.h"

namespace {

namespace fs = std::filesystem;
using namespace snookie;

// The Fig. 9 world run for `duration` seconds into a temporary run folder.
const render::RunRecord& fig9_run(double duration) {
  static std::map<double, render::RunRecord> runs;
  if (auto it = runs.find(duration); it != runs.end()) return it->second;
  model::Model m = world::load_world(fs::path(SNOOKIE_WORLDS_DIR) / "fig9_wall45.yaml");
  m.sim.duration = duration;
  sim::Data d = sim::make_data(m);
  sim::run(m, d);
  const fs::path dir =
      fs::temp_directory_path() / ("snookie-render-bench-" + std::to_string(::getpid()) + "-" +
                                   std::to_string(static_cast<int>(duration)));
  fs::create_directories(dir);
  io::write_trajectory_csv(dir / "trajectory.csv", m, d);
  io::write_text(dir / "world.resolved.yaml", world::resolved_world_yaml(m));
  io::write_text(dir / "summary.json",
                 io::run_summary(m, d, 1, world::resolved_world_yaml(m)).dump(2));
  render::RunRecord r = render::load_run(dir);
  fs::remove_all(dir);
  return runs.emplace(duration, std::move(r)).first->second;
}

// Frames of `scene` drawn as a video draws them: a copy of the frame's scene (whose static part
// is shared through Scene::base) with `add_moving` applied, then drawn.
template <class AddMoving>
void frames_per_second(benchmark::State& state, const render::Scene& scene,
                       const render::Camera& cam, AddMoving add_moving) {
  auto backend = render::make_backend();
  const render::ViewOptions o{1280, 720, static_cast<int>(state.range(0))};
  for (auto _ : state) {
    render::Scene frame = scene;
    add_moving(frame);
    benchmark::DoNotOptimize(backend->draw(frame, cam, o));
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(scene.triangle_count());
}

// One video frame of the Fig. 9 run: the scene at mid-run through the follow camera, built as
// `snookie render --video` builds it (the static scene, then the moment).
void BM_Fig9Frame(benchmark::State& state) {
  const render::RunRecord& run = fig9_run(15);
  const size_t i = run.samples() / 2;
  frames_per_second(state, render::build_static_scene(run),
                    render::follow_camera(run.position(i), 0),
                    [&](render::Scene& s) { render::add_moment(s, run, i); });
}
BENCHMARK(BM_Fig9Frame)->Arg(4)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// A 100k-triangle object (a finely tessellated sphere) in front of the camera.
render::Scene sphere_100k() {
  render::Scene scene;
  render::add_sphere(scene, {0, 0, 0}, 1.0, {180, 160, 140, 255}, 158);  // 4·158² ≈ 100k
  return scene;
}

render::Camera sphere_camera() {
  render::Camera cam;
  cam.eye = {3, -2, 1.5};
  return cam;
}

// The object as a video has it: static, so frozen and uploaded once.
void BM_Mesh100kFrame(benchmark::State& state) {
  frames_per_second(state, render::freeze(sphere_100k()), sphere_camera(), [](render::Scene&) {});
}
BENCHMARK(BM_Mesh100kFrame)->Arg(4)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same object as moving geometry: uploaded again at every frame.
void BM_Mesh100kFrameUploaded(benchmark::State& state) {
  frames_per_second(state, sphere_100k(), sphere_camera(), [](render::Scene&) {});
}
BENCHMARK(BM_Mesh100kFrameUploaded)->Arg(4)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// Render and encode a 60 s run at 30 fps (1801 frames, 1280×720, 4× MSAA, veryfast x264).
void BM_Video60s(benchmark::State& state) {
  const render::RunRecord& run = fig9_run(60);
  auto backend = render::make_backend();
  const fs::path file =
      fs::temp_directory_path() / ("snookie-render-bench-" + std::to_string(::getpid()) + ".mp4");
  for (auto _ : state) {
    render::VideoEncoder video(file, {});
    const render::Scene fixed = render::build_static_scene(run);
    for (long k = 0; k <= 60 * 30; ++k) {
      const size_t i = run.index_at(static_cast<double>(k) / 30);
      render::Scene scene = fixed;
      render::add_moment(scene, run, i);
      render::Image frame =
          backend->draw(scene, render::follow_camera(run.position(i), 0), {1280, 720, 4});
      render::draw_hud(frame, run, i);
      video.add(frame);
    }
    video.finish();
  }
  fs::remove(file);
}
BENCHMARK(BM_Video60s)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  render::tune_allocator_for_rendering();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
