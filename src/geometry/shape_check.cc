#include "geometry/shape_check.h"

#include <fmt/format.h>

#include <cmath>

namespace snookie::geometry {
namespace {

bool finite(const math::Vec3& v) { return v.allFinite(); }

std::optional<ShapeProblem> vector(const char* field, const math::Vec3& v, bool nonzero) {
  if (!finite(v)) return ShapeProblem{field, "expected three finite numbers"};
  if (nonzero && !(v.norm() > 0)) return ShapeProblem{field, "expected a non-zero vector"};
  return std::nullopt;
}

std::optional<ShapeProblem> positive(const char* field, double x) {
  if (!std::isfinite(x))
    return ShapeProblem{field, fmt::format("expected a finite number, got {}", x)};
  if (!(x > 0)) return ShapeProblem{field, fmt::format("expected a positive number, got {}", x)};
  return std::nullopt;
}

template <class... P>
std::optional<ShapeProblem> first(P&&... problems) {
  std::optional<ShapeProblem> found;
  ((found = found ? found : std::forward<P>(problems)), ...);
  return found;
}

}  // namespace

std::optional<ShapeProblem> check_shape(const Shape& shape) {
  if (const Wall* w = std::get_if<Wall>(&shape)) {
    return first(vector("point", w->point, false), vector("normal", w->normal, true));
  }
  if (const Box* b = std::get_if<Box>(&shape)) {
    if (auto p = vector("center", b->center, false)) return p;
    if (!finite(b->half_extents)) return ShapeProblem{"size", "expected three finite numbers"};
    if (!(b->half_extents.minCoeff() > 0)) {
      return ShapeProblem{"size", "expected three positive edge lengths [m]"};
    }
    if (!b->rotation.coeffs().allFinite())
      return ShapeProblem{"rotation", "expected finite angles"};
    return std::nullopt;
  }
  if (const Cylinder* c = std::get_if<Cylinder>(&shape)) {
    return first(vector("center", c->center, false), vector("axis", c->axis, true),
                 positive("radius", c->radius), positive("length", c->length));
  }
  if (const Sphere* s = std::get_if<Sphere>(&shape)) {
    return first(vector("center", s->center, false), positive("radius", s->radius));
  }
  return std::nullopt;  // a mesh is checked as its file is read (mesh/triangle_mesh.h)
}

Shape normalized(Shape shape) {
  if (Wall* w = std::get_if<Wall>(&shape)) w->normal.normalize();
  if (Cylinder* c = std::get_if<Cylinder>(&shape)) c->axis.normalize();
  return shape;
}

}  // namespace snookie::geometry
