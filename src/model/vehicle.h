// Snookie's parameters as the vehicle file gives them, and the mass properties derived from them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/autopilot.h"
#include "flow/dipole.h"
#include "hydro/added_mass.h"
#include "hydro/drag.h"
#include "math/rotation.h"
#include "sensors/thermistor.h"
#include "sensors/thermistor_bank.h"

namespace snookie::model {

struct Thruster {
  std::string name;
  math::Vec3 position;   // thrust point relative to the hull centre, body axes [m]
  math::Vec3 direction;  // unit thrust direction for a positive command, body axes [-]
  double max_force = 7;  // |force| limit [N]
};

// A flow sensor on the nose sphere, at spherical angles about the body x axis: polar angle θ
// from the nose tip, azimuth φ from body +y (left) towards +z (up).
struct SensorSpec {
  std::string name;
  double polar = 0;    // θ [rad]
  double azimuth = 0;  // φ [rad]
  // Preferred direction s (the protective bow), body axes; default: along the meridian,
  // pointing backwards (the direction of the free-stream slip). Projected onto the tangent plane.
  std::optional<math::Vec3> direction;
  Thermistor thermistor;
};

// What a vehicle file holds. Positions are relative to the hull's geometric centre (which is
// the centre of buoyancy); the body frame B itself sits at the centre of gravity.
struct VehicleParams {
  std::string name = "snookie";
  double radius = 0.125;                      // a, nose and body radius [m]
  double length = 0.74;                       // L, overall length [m]
  std::optional<double> mass;                 // [kg]; default: neutral buoyancy ρ·V_capsule
  math::Vec3 cg_offset = math::Vec3::Zero();  // centre of gravity minus centre of buoyancy [m]
  double c_forward = 0.3;                     // c_fd [-]
  double c_side = 0.3;                        // c_sd [-]
  // Laminar skin friction on the wetted area (docs/physics.md, "Skin friction"); not in the
  // paper's model, so off by default.
  bool skin_friction = false;
  // Cross-flow drag by strip theory, which damps yaw and pitch (docs/physics.md, "Rotational
  // damping"); not in the paper's model, so off by default.
  bool strip_theory = false;
  std::vector<Thruster> thrusters;
  std::vector<SensorSpec> sensors;
  control::AutopilotGains autopilot;  // §V-D PD gains
};

// A sensor as the flow and sensor stages use it.
struct Sensor {
  std::string name;
  math::Vec3 position_N = math::Vec3::Zero();  // on the nose sphere, relative to N, body axes [m]
  math::Vec3 direction = math::Vec3::UnitX();  // unit preferred direction s, body axes [-]
  Thermistor thermistor;
};

// Everything the dynamics needs, expressed in the body frame at the centre of gravity.
struct Vehicle {
  VehicleParams params;
  double volume = 0;                           // displaced volume of the capsule hull [m³]
  double mass = 0;                             // m [kg]
  math::Mat3 inertia = math::Mat3::Zero();     // rigid-body inertia about G [kg m²]
  hydro::LambCoefficients lamb;                // of the spheroid b = L/2, a
  math::Mat6 rigid_mass = math::Mat6::Zero();  // M_RB about G
  math::Mat6 added_mass = math::Mat6::Zero();  // M_A about G
  math::Mat6 mu = math::Mat6::Zero();          // virtual mass μ = M_RB + M_A (eq 14)
  math::Mat6 mu_inv = math::Mat6::Zero();
  hydro::DragParams drag;
  math::Vec3 r_GB = math::Vec3::Zero();  // centre of buoyancy (hull centre) relative to G [m]
  math::Vec3 r_GN = math::Vec3::Zero();  // nose sphere centre relative to G [m]
  // Column i: the wrench (force; moment about G) of thruster i at a force of 1 N.
  Eigen::Matrix<double, 6, Eigen::Dynamic> thruster_matrix;
  std::vector<Sensor> sensors;
  sensors::ThermistorBank thermistors;  // the sensors' thermistors, vectorised
  // The sensors' positions relative to N and directions, in body axes, flow::kBatch at a time
  // as the flow stage reads them; a partial last batch repeats its first sensor.
  struct SensorBatch {
    flow::PointBatch position_N, direction;
  };
  std::vector<SensorBatch> sensor_batches;
};

// A sensor's position and preferred direction from its spherical angles on a nose of radius a.
Sensor place_sensor(const SensorSpec& spec, double nose_radius);

// Derives mass, inertia, added mass and thruster matrix; throws std::invalid_argument when the
// parameters make no physical sense (caught and located by the vehicle-file loader).
Vehicle build_vehicle(const VehicleParams& params, double water_density);

// Moves a 6x6 mass matrix given about the point C to the point G, r_GC = C - G [m]:
// velocities at C are ν_C = H ν_G with H = [[1, -r_GC×], [0, 1]], so M_G = Hᵀ M_C H.
math::Mat6 shift_mass_matrix(const math::Mat6& m_C, const math::Vec3& r_GC);

}  // namespace snookie::model
