#include "flow/dipole.h"
#include "flow/flow_model.h"

namespace snookie::flow {
namespace {

// The mirror sphere of the nose in plane p (eq 6): centre N - 2D with D = ((N - q)·n) n, the
// wall-to-centre vector, moving with V' = V - 2n(n·V).
struct Image {
  math::Vec3 center, velocity;
};
Image mirror_image(const Nose& nose, const TangentPlane& p) {
  const math::Vec3 D = (nose.center - p.point).dot(p.normal) * p.normal;
  return {nose.center - 2 * D, nose.velocity - 2 * p.normal * p.normal.dot(nose.velocity)};
}

}  // namespace

math::Vec3 MirrorSphereFlow::velocity(const Nose& nose, const std::vector<TangentPlane>& planes,
                                      const math::Vec3& r) const {
  math::Vec3 v = dipole_velocity(r - nose.center, nose.velocity, nose.radius);
  for (const TangentPlane& p : planes) {
    const Image image = mirror_image(nose, p);
    v += dipole_velocity(r - image.center, image.velocity, nose.radius);  // eq (6)
  }
  return v;
}

void MirrorSphereFlow::velocities(const Nose& nose, const std::vector<TangentPlane>& planes,
                                  const PointBatch& r, PointBatch& v) const {
  v.setZero();
  add_dipole_velocities(r, nose.center, nose.velocity, nose.radius, v);
  for (const TangentPlane& p : planes) {
    const Image image = mirror_image(nose, p);
    add_dipole_velocities(r, image.center, image.velocity, nose.radius, v);  // eq (6)
  }
}

std::shared_ptr<const FlowModel> make_flow_model(const std::string& name) {
  if (name == "mirror") return std::make_shared<MirrorSphereFlow>();
  if (name == "exact") return std::make_shared<ExactSphereFlow>();
  return nullptr;
}

}  // namespace snookie::flow
