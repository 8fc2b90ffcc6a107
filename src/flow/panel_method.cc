#include "flow/panel_method.h"

#include <cmath>
#include <stdexcept>

namespace snookie::flow {
namespace {

math::Vec3 mirror(const WallPlane& w, const math::Vec3& p) {
  return p - 2 * (p - w.point).dot(w.normal) * w.normal;
}

// The mirror image of a panel: its vertices mirrored and their order reversed, so that its
// normal is the mirrored normal.
SourcePanel mirror(const WallPlane& w, const SourcePanel& p) {
  if (p.count == 3)
    return make_source_panel(mirror(w, p.vertex[2]), mirror(w, p.vertex[1]),
                             mirror(w, p.vertex[0]));
  return make_source_panel(mirror(w, p.vertex[3]), mirror(w, p.vertex[2]), mirror(w, p.vertex[1]),
                           mirror(w, p.vertex[0]));
}

}  // namespace

std::vector<SourcePanel> body_of_revolution(const Profile& profile, int segments, double azimuth0) {
  const size_t n = profile.x.size();
  if (n < 3 || n != profile.radius.size() || segments < 3)
    throw std::invalid_argument(
        "body_of_revolution: expected 3 or more profile points and segments");
  // From the nose tip backwards: x falling, radius 0 at both ends and positive between.
  bool ok = profile.radius.front() == 0 && profile.radius.back() == 0;
  const double size = profile.x.front() - profile.x.back();
  for (size_t k = 1; k < n; ++k) ok = ok && profile.x[k] < profile.x[k - 1] - 1e-9 * size;
  for (size_t k = 1; k + 1 < n; ++k) ok = ok && profile.radius[k] > 0;
  if (!ok)
    throw std::invalid_argument(
        "body_of_revolution: expected x falling from tip to tail, radius 0 only at the ends");
  const double step = 2 * M_PI / segments;
  // A point of the surface at profile point k and azimuth phi (from +y towards +z).
  auto at = [&](size_t k, double phi) {
    return math::Vec3(profile.x[k], profile.radius[k] * std::cos(phi),
                      profile.radius[k] * std::sin(phi));
  };
  std::vector<SourcePanel> panels;
  for (size_t k = 0; k + 1 < profile.x.size(); ++k) {
    for (int j = 0; j < segments; ++j) {
      const double p0 = azimuth0 + (j - 0.5) * step, p1 = p0 + step;
      // Counter-clockwise seen from outside (the normal outwards): a, d, c, b.
      const math::Vec3 a = at(k, p0), b = at(k, p1), c = at(k + 1, p1), d = at(k + 1, p0);
      if (profile.radius[k] == 0)
        panels.push_back(make_source_panel(a, d, c));
      else if (profile.radius[k + 1] == 0)
        panels.push_back(make_source_panel(a, c, b));
      else
        panels.push_back(make_source_panel(a, d, c, b));
    }
  }
  return panels;
}

Profile sphere_profile(double a, int rings) { return spheroid_profile(a, a, rings); }

Profile spheroid_profile(double A, double B, int rings) {
  Profile p;
  for (int i = 0; i <= rings; ++i) {
    const double t = M_PI * i / rings;
    p.x.push_back(A * std::cos(t));
    p.radius.push_back(i == 0 || i == rings ? 0.0 : B * std::sin(t));
  }
  return p;
}

Profile capsule_profile(double a, double length, int rings, int cylinder_rings) {
  const double half = length / 2 - a;  // the hemispheres' centres at +-half
  Profile p;
  for (int i = 0; i <= rings; ++i) {  // the nose, tip to equator
    const double t = 0.5 * M_PI * i / rings;
    p.x.push_back(half + a * std::cos(t));
    p.radius.push_back(i == 0 ? 0.0 : a * std::sin(t));
  }
  for (int i = 1; i < cylinder_rings && half > 0; ++i) {  // none for a sphere (L = 2a)
    p.x.push_back(half - 2 * half * i / cylinder_rings);
    p.radius.push_back(a);
  }
  for (int i = half > 0 ? 0 : 1; i <= rings; ++i) {  // the tail, equator to tip
    const double t = 0.5 * M_PI * i / rings;
    p.x.push_back(-half - a * std::sin(t));
    p.radius.push_back(i == rings ? 0.0 : a * std::cos(t));
  }
  return p;
}

PanelSolution::PanelSolution(std::vector<SourcePanel> panels, const math::Vec3& V,
                             const std::vector<WallPlane>& walls)
    : panels_(std::move(panels)), V_(V) {
  if (walls.size() > 2) throw std::invalid_argument("panel method: at most two walls");
  for (const WallPlane& w : walls)
    if (std::abs(w.normal.norm() - 1) > 1e-9)
      throw std::invalid_argument("panel method: a wall's normal must be a unit vector");
  if (walls.size() == 2 && std::abs(walls[0].normal.dot(walls[1].normal)) > 1e-12)
    throw std::invalid_argument("panel method: two walls must meet at right angles");
  for (const WallPlane& w : walls)
    for (const SourcePanel& p : panels_)
      if ((p.centroid - w.point).dot(w.normal) <= 0)
        throw std::invalid_argument("panel method: a panel lies on a wall's dry side");
  const auto mirrored = [](const std::vector<SourcePanel>& from, const WallPlane& w) {
    std::vector<SourcePanel> out;
    for (const SourcePanel& p : from) out.push_back(mirror(w, p));
    return out;
  };
  if (!walls.empty()) images_.push_back(mirrored(panels_, walls[0]));
  if (walls.size() == 2) {
    images_.push_back(mirrored(panels_, walls[1]));
    images_.push_back(mirrored(images_[0], walls[1]));  // the image of the image
  }
  const auto n = static_cast<Eigen::Index>(panels_.size());
  Eigen::MatrixXd A(n, n);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const SourcePanel& pi = panels_[static_cast<size_t>(i)];
    for (Eigen::Index j = 0; j < n; ++j)
      A(i, j) = induced(static_cast<size_t>(j), pi.centroid).dot(pi.normal);
    b[i] = V_.dot(pi.normal);
  }
  sigma_ = A.partialPivLu().solve(b);
}

math::Vec3 PanelSolution::induced(size_t j, const math::Vec3& x) const {
  math::Vec3 v = source_panel_velocity(panels_[j], x);
  for (const std::vector<SourcePanel>& image : images_) v += source_panel_velocity(image[j], x);
  return v;
}

double PanelSolution::induced_potential(size_t j, const math::Vec3& x) const {
  double phi = source_panel_potential(panels_[j], x);
  for (const std::vector<SourcePanel>& image : images_) phi += source_panel_potential(image[j], x);
  return phi;
}

math::Vec3 PanelSolution::velocity(const math::Vec3& x) const {
  math::Vec3 v = math::Vec3::Zero();
  for (size_t j = 0; j < panels_.size(); ++j)
    v += sigma_[static_cast<Eigen::Index>(j)] * induced(j, x);
  return v;
}

double PanelSolution::potential(const math::Vec3& x) const {
  double phi = 0;
  for (size_t j = 0; j < panels_.size(); ++j)
    phi += sigma_[static_cast<Eigen::Index>(j)] * induced_potential(j, x);
  return phi;
}

double PanelSolution::added_mass() const {
  double sum = 0;
  for (const SourcePanel& p : panels_) sum += potential(p.centroid) * V_.dot(p.normal) * p.area;
  return -sum / V_.squaredNorm();
}

double PanelSolution::flux_residual() const {
  double worst = 0;
  for (const SourcePanel& p : panels_)
    worst = std::max(worst, std::abs((velocity(p.centroid) - V_).dot(p.normal)));
  return worst / V_.norm();
}

}  // namespace snookie::flow
