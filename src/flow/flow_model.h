// Flow at the nose: an interface, so that models other than the paper's mirror spheres (an exact
// sphere-wall series, say) plug in behind it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "flow/dipole.h"
#include "math/rotation.h"

namespace snookie::flow {

// The nose sphere, world frame.
struct Nose {
  math::Vec3 center = math::Vec3::Zero();    // N [m]
  math::Vec3 velocity = math::Vec3::Zero();  // velocity of N [m/s]
  double radius = 0.125;                     // a [m]
};

// An obstacle near the nose, replaced by its tangent plane at the surface point nearest N.
struct TangentPlane {
  int obstacle = -1;                        // index into Model::obstacles
  math::Vec3 point = math::Vec3::Zero();    // nearest surface point [m]
  math::Vec3 normal = math::Vec3::UnitX();  // outward unit normal, towards N [-]
};

class FlowModel {
 public:
  virtual ~FlowModel() = default;
  virtual std::string name() const = 0;
  // Fluid velocity [m/s] in the world frame at r [m] (on or outside the nose sphere).
  virtual math::Vec3 velocity(const Nose& nose, const std::vector<TangentPlane>& planes,
                              const math::Vec3& r) const = 0;
  // velocity() at every row of r [m] into v [m/s], for the sensor stage's hot path; a model
  // overrides it to share work across the points. The default asks velocity() row by row.
  virtual void velocities(const Nose& nose, const std::vector<TangentPlane>& planes,
                          const PointBatch& r, PointBatch& v) const {
    for (int i = 0; i < kBatch; ++i) v.row(i) = velocity(nose, planes, r.row(i).transpose());
  }
};

// The paper's model (eqs 6-7): the nose's dipole plus, per plane, the dipole of a mirror sphere
// at N - 2D moving with V' = V - 2n(n·V), D = ((N - q)·n) n the wall-to-centre vector.
class MirrorSphereFlow final : public FlowModel {
 public:
  std::string name() const override { return "mirror"; }
  math::Vec3 velocity(const Nose& nose, const std::vector<TangentPlane>& planes,
                      const math::Vec3& r) const override;
  // The images are placed once for all the points; the sum is velocity()'s, term by term.
  void velocities(const Nose& nose, const std::vector<TangentPlane>& planes, const PointBatch& r,
                  PointBatch& v) const override;
};

// The exact potential flow of the nose sphere near each plane (flow/sphere_wall.h): the mirror
// model plus, per plane, the tabulated difference between the exact sphere-wall solution and the
// mirror sphere (flow/sphere_wall_table.h). Each plane's difference is the one it makes alone:
// the planes' mutual images are left out, as the mirror model leaves them out (docs/sensors.md).
//
// Untabulated (`tabulated` false), each call solves the sphere-wall problem at each plane's
// distance instead (milliseconds a call): the reference for tools and tests. Both clamp h to
// the table's range.
class ExactSphereFlow final : public FlowModel {
 public:
  explicit ExactSphereFlow(bool tabulated = true);  // the first tabulated one builds the table
  std::string name() const override { return "exact"; }
  math::Vec3 velocity(const Nose& nose, const std::vector<TangentPlane>& planes,
                      const math::Vec3& r) const override;
  void velocities(const Nose& nose, const std::vector<TangentPlane>& planes, const PointBatch& r,
                  PointBatch& v) const override;

 private:
  bool tabulated_;
};

// A flow model by world-file name ("mirror", "exact"); nullptr for an unknown name.
std::shared_ptr<const FlowModel> make_flow_model(const std::string& name);

}  // namespace snookie::flow
