// A planar polygon carrying a unit, constant source density: the velocity it induces and its
// potential, in closed form (the panel method's kernel, flow/panel_method.h).
//
// Velocity v(x) = (1/4 pi) integral (x - y)/|x - y|^3 dS_y (the flow leaves the sheet on both
// sides) and potential phi(x) = -(1/4 pi) integral dS_y/|x - y|, so that v = grad phi. In the
// panel's plane v is the edges' sum (1/4 pi) sum_k ln((r_k + r_k+1 + d_k)/(r_k + r_k+1 - d_k)) nu_k
// (nu_k the edge's outward normal in the plane); normal to it, v is the signed solid angle the
// panel subtends over 4 pi, +1/2 just above the panel's inside and -1/2 just below.
#pragma once

#include <array>

#include "math/rotation.h"

namespace snookie::flow {

// A planar convex polygon with 3 or 4 vertices, counter-clockwise about its normal.
struct SourcePanel {
  std::array<math::Vec3, 4> vertex{};
  int count = 4;
  math::Vec3 normal = math::Vec3::UnitZ();  // unit
  math::Vec3 centroid = math::Vec3::Zero();
  double area = 0;
};

// The panel through these vertices (3 or 4; a 4th equal to the 3rd makes a triangle), its
// normal from their order; four vertices are projected onto their mean plane. Throws
// std::invalid_argument for a panel without area.
SourcePanel make_source_panel(const math::Vec3& a, const math::Vec3& b, const math::Vec3& c,
                              const math::Vec3& d);
SourcePanel make_source_panel(const math::Vec3& a, const math::Vec3& b, const math::Vec3& c);

// The velocity at x; at a point of the panel itself (its centroid, say), the limit from the
// side the normal points to.
math::Vec3 source_panel_velocity(const SourcePanel& p, const math::Vec3& x);
double source_panel_potential(const SourcePanel& p, const math::Vec3& x);

}  // namespace snookie::flow
