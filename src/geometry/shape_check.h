// The rules every obstacle shape obeys, whether a world file or code gave it: finite numbers, a
// non-zero wall normal and cylinder axis, positive sizes. One checker for both, so that a shape
// is refused with the same words wherever it comes from.
#pragma once

#include <optional>
#include <string>

#include "geometry/obstacles.h"

namespace snookie::geometry {

// What is wrong with a shape as given (directions not yet normalised), its field named as world
// files write it ("normal", "size", "radius", ...), and what was expected.
struct ShapeProblem {
  std::string field;
  std::string expected;
};
std::optional<ShapeProblem> check_shape(const Shape& shape);

// The shape with its wall normal or cylinder axis made unit; check_shape passed first.
Shape normalized(Shape shape);

}  // namespace snookie::geometry
