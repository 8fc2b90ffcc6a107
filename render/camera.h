// Cameras: perspective or orthographic, looking from `eye` at `target`. The projection is the
// same one the GL backend uses, so tests and overlays can find a world point in the image.
#pragma once

#include <Eigen/Core>

#include "canvas.h"
#include "math/rotation.h"

namespace snookie::render {

struct Camera {
  math::Vec3 eye{3, -3, 2};
  math::Vec3 target = math::Vec3::Zero();
  math::Vec3 up = math::Vec3::UnitZ();
  bool orthographic = false;
  double fov_y_deg = 40;                    // perspective: vertical field of view [deg]
  double half_height = 1;                   // orthographic: half the visible height [m]
  double near_clip = 0.02, far_clip = 500;  // [m]

  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect) const;
  // Pixel coordinates (x right, y down, origin at the top-left corner) of a world point in a
  // width × height image, and its distance along the viewing direction.
  Vec2 project(const math::Vec3& p, int width, int height, double* depth = nullptr) const;
};

// An axis-aligned box of world points.
struct Bounds {
  math::Vec3 lo = math::Vec3::Constant(1e300), hi = math::Vec3::Constant(-1e300);
  void add(const math::Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool valid() const { return (hi.array() >= lo.array()).all(); }
  math::Vec3 centre() const { return (lo + hi) / 2; }
  math::Vec3 size() const { return hi - lo; }
};

// Orthographic views that frame `b` with a margin: from above (x right, y up) and from the
// side (x right, z up).
Camera top_camera(const Bounds& b, double aspect, double margin = 0.15);
Camera side_camera(const Bounds& b, double aspect, double margin = 0.15);
// A perspective view that holds `b`, looking at its centre from the direction given by azimuth
// (from +x towards +y) and elevation (above the horizontal) [deg]; the default is from
// behind-left and above.
Camera perspective_camera(const Bounds& b, double aspect, double azimuth_deg = -130,
                          double elevation_deg = 31);
// Follows the vehicle: behind and above it, looking at `target` along `heading` [rad].
Camera follow_camera(const math::Vec3& target, double heading, double distance = 2.5);

}  // namespace snookie::render
