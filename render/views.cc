#include "views.h"

#include <fmt/format.h>

#include <cmath>

namespace snookie::render {

void draw_caption(Image& image, const std::string& text, int x, int y, int px) {
  Canvas c(image);
  const double w = c.text_width(text, px);
  c.fill_rect({static_cast<double>(x), static_cast<double>(y), x + w + 16, y + px * 1.6},
              {0, 0, 0, 150});
  c.text(text, {x + 8.0, y + px * 1.15}, px, {255, 255, 255, 255});
}

void draw_hud(Image& image, const RunRecord& run, size_t i) {
  const std::string text =
      fmt::format("t = {:6.2f} s   {}   {:.3f} m/s   depth {:.2f} m", run.time(i),
                  phase_label(run.phase(i)), run.speed(i), -run.position(i).z());
  draw_caption(image, text, 12, 12, std::max(14, image.height() / 40));
}

Image render_views(Backend& backend, const RunRecord& run, const ImageOptions& o) {
  const size_t last = run.samples() - 1;
  const Scene scene = build_scene(run, last, o.scene);
  const Bounds b = run_bounds(run);
  const int wp = o.width * 2 / 3 / 2 * 2, wo = o.width - wp, ho = o.height / 2;
  Image out(o.width, o.height, {0, 0, 0, 255});

  const Image persp = backend.draw(
      scene,
      perspective_camera(b, static_cast<double>(wp) / o.height, o.azimuth_deg, o.elevation_deg),
      {wp, o.height, o.samples});
  out.blit(persp, 0, 0);
  Scene flat = scene;
  flat.fog = false;
  flat.lines_on_top = true;  // a map: the path stays visible over the obstacles
  const Image top =
      backend.draw(flat, top_camera(b, static_cast<double>(wo) / ho), {wo, ho, o.samples});
  out.blit(top, wp, 0);
  const Image side = backend.draw(flat, side_camera(b, static_cast<double>(wo) / (o.height - ho)),
                                  {wo, o.height - ho, o.samples});
  out.blit(side, wp, ho);

  Canvas c(out);
  c.line({static_cast<double>(wp), 0}, {static_cast<double>(wp), static_cast<double>(o.height)}, 2,
         {0, 0, 0, 255});
  c.line({static_cast<double>(wp), static_cast<double>(ho)},
         {static_cast<double>(o.width), static_cast<double>(ho)}, 2, {0, 0, 0, 255});
  const int px = std::max(13, o.height / 50);
  const std::string outcome = run.summary.value("outcome", std::string("?"));
  draw_caption(out, fmt::format("{}: {} after {:.1f} s", run.name, outcome, run.time(last)), 10, 10,
               px);
  draw_caption(out, "top: x right, y up", wp + 8, 8, px);
  draw_caption(out, "side: x right, z up", wp + 8, ho + 8, px);
  // Legend of the path colours.
  int y = o.height - 3 * (px + 10) - 10;
  for (int phase = 0; phase < 3; ++phase) {
    c.fill_rect({10, static_cast<double>(y), 34, y + px * 0.6 + 0.0}, phase_color(phase));
    c.text(phase_label(phase), {42, y + px * 0.7}, px, {255, 255, 255, 255});
    y += px + 10;
  }
  return out;
}

}  // namespace snookie::render
