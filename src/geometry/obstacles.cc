#include "geometry/obstacles.h"

namespace snookie::geometry {

const char* shape_type_name(const Shape& shape) {
  struct Name {
    const char* operator()(const Wall&) const { return "wall"; }
    const char* operator()(const Box&) const { return "box"; }
    const char* operator()(const Cylinder&) const { return "cylinder"; }
    const char* operator()(const Sphere&) const { return "sphere"; }
    const char* operator()(const Mesh&) const { return "mesh"; }
  };
  return std::visit(Name{}, shape);
}

}  // namespace snookie::geometry
