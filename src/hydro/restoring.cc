#include "hydro/restoring.h"

namespace snookie::hydro {

math::Vec6 restoring_wrench(const math::Quat& q_WB, double weight, double buoyancy,
                            const math::Vec3& r_GB_B) {
  const math::Vec3 up_B = q_WB.conjugate() * math::Vec3::UnitZ();
  const math::Vec3 f_buoyancy = buoyancy * up_B;
  math::Vec6 w;
  w.head<3>() = f_buoyancy - weight * up_B;
  w.tail<3>() = r_GB_B.cross(f_buoyancy);  // weight acts at G: no moment about G
  return w;
}

}  // namespace snookie::hydro
