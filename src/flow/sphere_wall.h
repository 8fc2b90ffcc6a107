// The exact potential flow of a sphere translating near a plane wall, the solution the paper's
// single mirror sphere approximates (§IV: "an infinite series of mirror spheres").
//
// Units and frame: lengths in the sphere's radius a, velocities in |V|; the origin at the
// sphere's centre, z along the wall's normal towards the centre, the wall at z = -h (h is the
// centre-to-wall distance over a, h > 1). By linearity any motion is the sum of two: along +z
// (normal: away from the wall) and along +x (parallel).
//
// The potential is a sum of exterior harmonics about the centre, each with its mirror image in
// the wall, phi(r) = sum_l A_l [E_l(r) + E_l(M r)] with M the reflection in the wall
// (x, y, z) -> (x, y, -2h - z). The wall's no-flux condition holds term by term; the sphere's,
// dphi/dr = V.r at r = 1, is imposed by Galerkin projection on the Legendre functions up to the
// truncation order L (Gauss-Legendre quadrature, exact for the projection to rounding). Normal
// motion is axisymmetric, E_l = r^-(l+1) P_l(cos t); parallel motion is E_l = r^-(l+1) P_l^1(cos t)
// cos(phi) with P_l^1 = sin(t) P_l' (no Condon-Shortley phase).
//
// Solved by successive reflections instead (A from the free sphere's dipole, then the sphere's
// response to its images' field, and again), the series starts at the paper's mirror model: zero
// reflections is the free dipole plus its image, eq (6).
#pragma once

#include <Eigen/Dense>

#include "math/rotation.h"

namespace snookie::flow {

enum class WallMotion { kNormal, kParallel };

struct SphereWallSolution {
  double h = 2;  // centre-to-wall distance over the radius
  WallMotion motion = WallMotion::kNormal;
  Eigen::VectorXd A;  // A_1 .. A_L (index l - 1)
};

// The truncation order at which the sphere's multipole series converges to `tolerance` at h:
// the image system's limit point lies h - sqrt(h^2 - 1) from the centre, and the series
// converges on the sphere like that distance to the power L.
int sphere_wall_order(double h, double tolerance = 1e-12);

// The solution at h (> 1) to order L (sphere_wall_order(h) when 0), by a direct solve.
SphereWallSolution solve_sphere_wall(double h, WallMotion motion, int order = 0);
// The same by `reflections` successive reflections (0: the paper's mirror model).
SphereWallSolution reflect_sphere_wall(double h, WallMotion motion, int order, int reflections);

// The solution less the paper's mirror model (the free dipole A_1 = -1/2 with its image): the
// part the mirror model leaves out.
SphereWallSolution difference_from_mirror(SphereWallSolution s);

// The fluid velocity grad(phi) [|V|] at p [a] (local frame, outside the sphere, on the water
// side of the wall), and the potential [|V| a].
math::Vec3 sphere_wall_velocity(const SphereWallSolution& s, const math::Vec3& p);
double sphere_wall_potential(const SphereWallSolution& s, const math::Vec3& p);

// The added-mass coefficient C_m for this motion: the fluid's kinetic energy over that of a
// displaced volume of water moving with V (a free sphere: 1/2).
double sphere_wall_added_mass(const SphereWallSolution& s);

}  // namespace snookie::flow
