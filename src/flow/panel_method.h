// A source panel method for a rigid body translating near a plane wall (Hess and Smith): the
// body's surface as planar panels of constant source density (flow/source_panel.h), each with its
// mirror image in the wall so that the wall needs no panels; the no-flux condition at every
// panel's centroid gives the densities. It checks the exact sphere-wall flow (flow/sphere_wall.h)
// by an independent method and solves what that cannot: the whole hull near a wall.
//
// First-order accurate: the surface velocity at the centroids and the added mass converge like
// the panels' size (tests/flow/panel_method_test.cc measures it against closed forms).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "flow/source_panel.h"
#include "math/rotation.h"

namespace snookie::flow {

// A body of revolution about +x: its profile from the nose tip (radius 0) to the tail (radius
// 0) as (x, radius) pairs, in panels of `segments` azimuthal steps between successive profile
// points, the first step centred on azimuth `azimuth0` (measured from +y towards +z).
struct Profile {
  std::vector<double> x, radius;
};
std::vector<SourcePanel> body_of_revolution(const Profile& profile, int segments,
                                            double azimuth0 = 0);

// Profiles: a sphere of radius a centred at the origin, `rings` polar steps; a prolate spheroid
// of semi-axes (A along x, B); a capsule of radius a and overall length L along x centred at the
// origin (hemispheres of `rings` steps from tip to equator, a cylinder of `cylinder_rings`).
Profile sphere_profile(double a, int rings);
Profile spheroid_profile(double A, double B, int rings);
Profile capsule_profile(double a, double length, int rings, int cylinder_rings);

// The plane wall: points p with (p - point).normal >= 0 are water.
struct WallPlane {
  math::Vec3 point = math::Vec3::Zero();
  math::Vec3 normal = math::Vec3::UnitX();  // unit
};

class PanelSolution {
 public:
  // The densities for the panels (world frame) translating with V, with the walls' images: no
  // wall, one, or two at right angles (a corner: the images in each and the image of the image,
  // which the reflections' commuting makes exact). Throws std::invalid_argument for a panel on a
  // wall's dry side, more than two walls, or two that are not at right angles.
  PanelSolution(std::vector<SourcePanel> panels, const math::Vec3& V,
                const std::vector<WallPlane>& walls);
  PanelSolution(std::vector<SourcePanel> panels, const math::Vec3& V,
                const std::optional<WallPlane>& wall)
      : PanelSolution(std::move(panels), V,
                      wall ? std::vector<WallPlane>{*wall} : std::vector<WallPlane>{}) {}

  const std::vector<SourcePanel>& panels() const { return panels_; }
  const Eigen::VectorXd& sigma() const { return sigma_; }
  // The fluid's velocity at x [as V]; at a panel's centroid, the limit from the water's side.
  math::Vec3 velocity(const math::Vec3& x) const;
  // The velocity at panel i's centroid (the surface velocity there).
  math::Vec3 surface_velocity(int i) const {
    return velocity(panels_[static_cast<size_t>(i)].centroid);
  }
  double potential(const math::Vec3& x) const;
  // The fluid's kinetic energy over rho |V|^2 / 2: -(1/|V|^2) sum_i phi_i (V.n_i) A_i, the
  // added mass along V [rho * volume units]; over the body's volume it is C_m.
  double added_mass() const;
  // The largest |(v - V).n| over the centroids over |V|, the no-flux residual (zero to rounding).
  double flux_residual() const;

 private:
  // The velocity panel j (with its images) induces at x for unit density.
  math::Vec3 induced(size_t j, const math::Vec3& x) const;
  double induced_potential(size_t j, const math::Vec3& x) const;

  std::vector<SourcePanel> panels_;
  math::Vec3 V_;
  std::vector<std::vector<SourcePanel>> images_;  // per image system, one per panel
  Eigen::VectorXd sigma_;
};

}  // namespace snookie::flow
