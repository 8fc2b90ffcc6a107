// A GL-free description of what to draw: lit triangles and screen-width lines, world frame
// (z up). Built from a Model and a recorded run by scene_builder; drawn by a Backend.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "image.h"
#include "math/rotation.h"
#include "mesh/triangle_mesh.h"

namespace snookie::render {

struct SceneVertex {
  float position[3];
  float normal[3];
  Rgba color;
};

struct LineVertex {
  float position[3];
  Rgba color;
};

struct Scene {
  // Closed surfaces (spheres, boxes, cylinders, capsules, arrows, closed meshes), counter-
  // clockwise seen from outside: drawn one-sided, since their back faces are hidden anyway and
  // culling them halves what the rasterizer does (most for big meshes).
  std::vector<SceneVertex> triangles;  // three vertices per triangle
  // Meshes and spheres share their vertices: fewer vertex-shader runs for big meshes.
  std::vector<SceneVertex> indexed_vertices;
  std::vector<std::uint32_t> indices;  // three per triangle into indexed_vertices
  // Open surfaces (planes, single triangles, open meshes): seen from both sides.
  std::vector<SceneVertex> open_triangles;  // three vertices per triangle
  std::vector<std::uint32_t> open_indices;  // three per triangle into indexed_vertices
  std::vector<LineVertex> lines;            // two vertices per segment
  // More geometry, drawn with this scene's settings and shared by its copies: the part of a
  // video frame that does not move (see freeze). A backend keeps it in GPU buffers for as long as
  // the same object is shared, so a copy with the moving parts added uploads only those.
  std::shared_ptr<const Scene> base;
  float line_width_px = 3;           // width of every line [px]
  Rgba background{18, 52, 74, 255};  // water
  bool fog = true;                   // tint with distance to the water colour (perspective)
  bool lines_on_top = false;         // lines ignore depth (orthographic maps of the path)

  size_t triangle_count() const {
    return (triangles.size() + open_triangles.size()) / 3 +
           (indices.size() + open_indices.size()) / 3 + (base ? base->triangle_count() : 0);
  }
};

// Moves the geometry of `s` into a shared, immutable base of the returned scene (which keeps the
// drawing settings of `s`): copies of the result are cheap and share one upload.
Scene freeze(Scene s);

// Tessellated primitives appended to a scene.
// A lone triangle is open: seen from both sides.
void add_triangle(Scene& s, const math::Vec3& a, const math::Vec3& b, const math::Vec3& c,
                  Rgba color);
void add_sphere(Scene& s, const math::Vec3& centre, double radius, Rgba color, int rings = 24);
void add_box(Scene& s, const math::Vec3& centre, const math::Quat& rotation,
             const math::Vec3& half_extents, Rgba color);
// A closed cylinder (with caps) around `axis` through `centre`.
void add_cylinder(Scene& s, const math::Vec3& centre, const math::Vec3& axis, double radius,
                  double length, Rgba color, int sides = 32);
// A capsule along the local x axis of `rotation` (total length incl. the hemispheres).
void add_capsule(Scene& s, const math::Vec3& centre, const math::Quat& rotation, double radius,
                 double length, Rgba color, int sides = 32);
// The part of the plane through `point` with `normal` inside the box [lo, hi] (nothing when the
// plane misses the box).
void add_plane_in_box(Scene& s, const math::Vec3& point, const math::Vec3& normal,
                      const math::Vec3& lo, const math::Vec3& hi, Rgba color);
// A square patch of the plane through `point` with `normal`, centred at `point`.
void add_plane_patch(Scene& s, const math::Vec3& point, const math::Vec3& normal, double half_size,
                     Rgba color);
void add_arrow(Scene& s, const math::Vec3& from, const math::Vec3& direction, double length,
               double radius, Rgba color);
void add_line(Scene& s, const math::Vec3& a, const math::Vec3& b, Rgba color);
// A triangle mesh in world coordinates, shaded with area-weighted vertex normals; one-sided when
// the mesh is closed.
void add_mesh(Scene& s, const mesh::TriangleMesh& mesh, Rgba color);
void add_line(Scene& s, const math::Vec3& a, const math::Vec3& b, Rgba color_a, Rgba color_b);

}  // namespace snookie::render
