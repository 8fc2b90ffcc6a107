#include "flow/dipole.h"
#include "flow/flow_model.h"

namespace snookie::flow {

math::Vec3 MirrorSphereFlow::velocity(const Nose& nose, const std::vector<TangentPlane>& planes,
                                      const math::Vec3& r) const {
  math::Vec3 v = dipole_velocity(r - nose.center, nose.velocity, nose.radius);
  for (const TangentPlane& p : planes) {
    const math::Vec3 D = (nose.center - p.point).dot(p.normal) * p.normal;
    const math::Vec3 mirror_center = nose.center - 2 * D;
    const math::Vec3 mirror_velocity = nose.velocity - 2 * p.normal * p.normal.dot(nose.velocity);
    v += dipole_velocity(r - mirror_center, mirror_velocity, nose.radius);  // eq (6)
  }
  return v;
}

std::shared_ptr<const FlowModel> make_flow_model(const std::string& name) {
  if (name == "mirror") return std::make_shared<MirrorSphereFlow>();
  return nullptr;
}

}  // namespace snookie::flow
