#include "camera.h"

#include <algorithm>
#include <cmath>

namespace snookie::render {

Eigen::Matrix4d Camera::view() const {
  const math::Vec3 f = (target - eye).normalized();
  math::Vec3 s = f.cross(up);
  if (s.norm() < 1e-9) s = f.cross(math::Vec3::UnitY());
  s.normalize();
  const math::Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  const double n = near_clip, f = far_clip;
  if (orthographic) {
    const double h = half_height, w = half_height * aspect;
    p(0, 0) = 1 / w;
    p(1, 1) = 1 / h;
    p(2, 2) = -2 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1;
  } else {
    const double t = 1 / std::tan(math::deg_to_rad(fov_y_deg) / 2);
    p(0, 0) = t / aspect;
    p(1, 1) = t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2 * f * n / (f - n);
    p(3, 2) = -1;
  }
  return p;
}

Vec2 Camera::project(const math::Vec3& p, int width, int height, double* depth) const {
  const Eigen::Vector4d e = view() * Eigen::Vector4d(p.x(), p.y(), p.z(), 1);
  if (depth) *depth = -e.z();
  const Eigen::Vector4d c = projection(static_cast<double>(width) / height) * e;
  const double x = c.x() / c.w(), y = c.y() / c.w();
  return {(x + 1) / 2 * width, (1 - y) / 2 * height};
}

namespace {

Bounds padded(const Bounds& b, double margin) {
  Bounds out = b;
  const double pad = std::max(0.2, margin * b.size().maxCoeff());
  out.lo.array() -= pad;
  out.hi.array() += pad;
  return out;
}

}  // namespace

Camera top_camera(const Bounds& b_in, double aspect, double margin) {
  const Bounds b = padded(b_in, margin);
  Camera c;
  c.orthographic = true;
  c.target = b.centre();
  c.eye = c.target + math::Vec3(0, 0, b.size().z() / 2 + 10);
  c.up = math::Vec3::UnitY();
  c.half_height = std::max(b.size().y() / 2, b.size().x() / 2 / aspect);
  c.far_clip = b.size().z() + 30;
  return c;
}

Camera side_camera(const Bounds& b_in, double aspect, double margin) {
  const Bounds b = padded(b_in, margin);
  Camera c;
  c.orthographic = true;
  c.target = b.centre();
  c.eye = c.target - math::Vec3(0, b.size().y() / 2 + 10, 0);
  c.up = math::Vec3::UnitZ();
  c.half_height = std::max(b.size().z() / 2, b.size().x() / 2 / aspect);
  c.far_clip = b.size().y() + 30;
  return c;
}

Camera perspective_camera(const Bounds& b, double aspect, double azimuth_deg,
                          double elevation_deg) {
  Camera c;
  c.target = b.centre();
  const double radius = std::max(0.5, b.size().norm() / 2);
  const double fov = math::deg_to_rad(c.fov_y_deg) * std::min(1.0, aspect);
  const double dist = radius / std::sin(fov / 2) * 1.05;
  const double az = math::deg_to_rad(azimuth_deg), el = math::deg_to_rad(elevation_deg);
  const math::Vec3 dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  c.eye = c.target + dist * dir;
  c.far_clip = dist + 4 * radius + 10;
  return c;
}

Camera follow_camera(const math::Vec3& target, double heading, double distance) {
  Camera c;
  c.target = target;
  c.eye =
      target + distance * math::Vec3(-std::cos(heading) * 0.85, -std::sin(heading) * 0.85, 0.53);
  return c;
}

}  // namespace snookie::render
