// `snookie render RUN_DIR`: images, videos and the dashboard of a finished run.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "commands.h"
#include "render/backend.h"
#include "render/dashboard.h"
#include "render/run_record.h"
#include "render/video.h"
#include "render/views.h"
#include "snookie/error.h"

namespace snookie::cli {
namespace {

using render::Image;
using render::RunRecord;

// Frames at every multiple of the frame interval, from the first sample to the last.
long frame_count(const RunRecord& run, const RenderOptions& o) {
  const double duration = run.time(run.samples() - 1) - run.time(0);
  return static_cast<long>(std::floor(duration * o.fps / o.speedup + 1e-9)) + 1;
}

void render_video(render::Backend& backend, const RunRecord& run, const RenderOptions& o,
                  const std::filesystem::path& file) {
  render::VideoOptions vo;
  vo.width = o.width;
  vo.height = o.height;
  vo.fps = o.fps;
  render::VideoEncoder video(file, vo);
  render::SceneOptions so;
  so.coloring = o.color == "speed" ? render::PathColoring::kSpeed : render::PathColoring::kPhase;
  const render::Scene fixed = render::build_static_scene(run);
  const render::Bounds bounds = render::run_bounds(run);
  const render::Camera overview = render::perspective_camera(
      bounds, static_cast<double>(o.width) / o.height, o.azimuth, o.elevation);
  const long frames = frame_count(run, o);
  render::Progress progress("video", frames, !o.quiet);
  for (long k = 0; k < frames; ++k) {
    const size_t i = run.index_at(run.time(0) + static_cast<double>(k) * o.speedup / o.fps);
    render::Scene scene = fixed;
    render::add_moment(scene, run, i, so);
    const render::Camera cam =
        o.camera == "follow"
            ? render::follow_camera(run.position(i), math::rpy_from_quat(run.orientation(i)).z())
            : overview;
    Image frame = backend.draw(scene, cam, {o.width, o.height, o.samples});
    render::draw_hud(frame, run, i);
    video.add(frame);
    progress.update(k + 1);
  }
  video.finish();
  progress.finish();
}

void render_dashboard_video(const RunRecord& run, const RenderOptions& o,
                            const std::filesystem::path& file) {
  render::VideoOptions vo;
  vo.width = o.width;
  vo.height = o.height;
  vo.fps = o.fps;
  render::VideoEncoder video(file, vo);
  const render::DashboardAnimator animator(run, {o.width, o.height});
  const long frames = frame_count(run, o);
  render::Progress progress("dashboard video", frames, !o.quiet);
  for (long k = 0; k < frames; ++k) {
    video.add(animator.frame(run.time(0) + static_cast<double>(k) * o.speedup / o.fps));
    progress.update(k + 1);
  }
  video.finish();
  progress.finish();
}

}  // namespace

void render_run_folder(const std::filesystem::path& dir, const std::string& name, bool quiet) {
  RenderOptions o;
  o.run_dir = dir.string();
  o.image = (dir / "views.png").string();
  o.path_plot = (dir / "path.png").string();
  o.dashboard = (dir / "dashboard.png").string();
  o.video = (dir / "run.mp4").string();
  o.quiet = quiet;
  RunRecord run = render::load_run(dir);
  run.name = name;
  render::tune_allocator_for_rendering();
  std::unique_ptr<render::Backend> backend = render::make_backend();
  if (backend->available()) {
    render::write_png(render::render_views(*backend, run, {o.width, o.height, o.samples, {}}),
                      o.image);
  }
  render::write_png(render::path_plot(run, o.width, o.height), o.path_plot);
  render::write_png(render::dashboard(run, INFINITY, {1600, 1000}), o.dashboard);
  if (backend->available()) {
    render_video(*backend, run, o, o.video);
  } else {
    spdlog::warn("built without OSMesa: no 3-D views and no video, only the plots");
  }
}

void add_render_options(CLI::App& app, RenderOptions& o) {
  app.add_option("run_dir", o.run_dir,
                 "A run folder written by `snookie run` or `snookie figure fig9`")
      ->required();
  app.add_option("--image", o.image, "Perspective, top and side views as PNG");
  app.add_option("--video", o.video, "MP4 of the run (ffmpeg, libx264)");
  app.add_option("--dashboard", o.dashboard, "The Fig.-4 dashboard as PNG");
  app.add_option("--dashboard-video", o.dashboard_video, "The dashboard as MP4, drawn over time");
  app.add_option("--path", o.path_plot, "The path seen from above with markers (Fig. 9) as PNG");
  app.add_option("--width", o.width, "Image and video width [px]")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  app.add_option("--height", o.height, "Image and video height [px]")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  app.add_option("--samples", o.samples, "Multisampling (1 = off)")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  app.add_option("--fps", o.fps, "Video frame rate")
      ->check(CLI::Range(1.0, 120.0))
      ->capture_default_str();
  app.add_option("--speedup", o.speedup, "Simulated seconds per video second")
      ->check(CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  app.add_option("--camera", o.camera, "Video camera: follow the vehicle, or fixed")
      ->check(CLI::IsMember({"follow", "fixed"}))
      ->capture_default_str();
  app.add_option("--azimuth", o.azimuth,
                 "Perspective view (image, fixed video camera): direction from +x towards +y [deg]")
      ->check(CLI::Range(-360.0, 360.0))
      ->capture_default_str();
  app.add_option("--elevation", o.elevation, "Perspective view: angle above the horizontal [deg]")
      ->check(CLI::Range(-89.0, 89.0))
      ->capture_default_str();
  app.add_option("--color", o.color, "Path colour: by controller phase or by speed")
      ->check(CLI::IsMember({"phase", "speed"}))
      ->capture_default_str();
  app.add_flag("--no-progress", o.quiet, "No progress bar on stderr");
}

int render_command(const RenderOptions& o) {
  RenderOptions opt = o;
  if (opt.image.empty() && opt.video.empty() && opt.dashboard.empty() &&
      opt.dashboard_video.empty() && opt.path_plot.empty()) {
    opt.image = (std::filesystem::path(opt.run_dir) / "views.png").string();
  }
  if ((!opt.video.empty() || !opt.dashboard_video.empty()) && (opt.width % 2 || opt.height % 2)) {
    spdlog::error("--width and --height must be even for a video (got {}x{})", opt.width,
                  opt.height);
    return kUsageError;
  }
  RunRecord run;
  try {
    run = render::load_run(opt.run_dir);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kUsageError;
  }
  try {
    render::tune_allocator_for_rendering();
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<render::Backend> backend = render::make_backend();
    render::SceneOptions so;
    so.coloring =
        opt.color == "speed" ? render::PathColoring::kSpeed : render::PathColoring::kPhase;
    if (!opt.image.empty()) {
      render::write_png(
          render::render_views(
              *backend, run, {opt.width, opt.height, opt.samples, so, opt.azimuth, opt.elevation}),
          opt.image);
      spdlog::info("wrote {}", opt.image);
    }
    if (!opt.path_plot.empty()) {
      render::write_png(render::path_plot(run, opt.width, opt.height), opt.path_plot);
      spdlog::info("wrote {}", opt.path_plot);
    }
    if (!opt.dashboard.empty()) {
      render::write_png(render::dashboard(run, INFINITY, {opt.width, opt.height}), opt.dashboard);
      spdlog::info("wrote {}", opt.dashboard);
    }
    if (!opt.video.empty()) {
      render_video(*backend, run, opt, opt.video);
      spdlog::info("wrote {}", opt.video);
    }
    if (!opt.dashboard_video.empty()) {
      render_dashboard_video(run, opt, opt.dashboard_video);
      spdlog::info("wrote {}", opt.dashboard_video);
    }
    spdlog::info("rendered in {:.1f} s",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}

}  // namespace snookie::cli
