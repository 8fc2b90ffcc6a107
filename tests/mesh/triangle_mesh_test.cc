// Welding, closedness, orientation and validation of triangle meshes.
#include "mesh/triangle_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "mesh/shapes.h"
#include "world/input_error.h"

namespace snookie::mesh {
namespace {

using math::Vec3;

// The cube as STL stores it: every triangle with its own three corners.
TriangleMesh soup(const TriangleMesh& m) {
  TriangleMesh s;
  s.source = "soup.stl";
  for (const auto& t : m.triangles) {
    const int base = static_cast<int>(s.vertices.size());
    for (int k : t) s.vertices.push_back(m.vertices[static_cast<std::size_t>(k)]);
    s.triangles.push_back({base, base + 1, base + 2});
  }
  return s;
}

std::string error_of(TriangleMesh m) {
  try {
    prepare(m);
  } catch (const world::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TriangleMesh, WeldingJoinsTheCornersOfATriangleSoup) {
  TriangleMesh s = soup(box_mesh({1, 2, 3}));
  ASSERT_EQ(s.vertices.size(), 36U);
  EXPECT_FALSE(is_closed(s));
  EXPECT_EQ(weld_vertices(s), 28U);
  EXPECT_EQ(s.vertices.size(), 8U);
  EXPECT_TRUE(is_closed(s));
}

TEST(TriangleMesh, MinusZeroWeldsWithZero) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {-0.0, 0, 0}};
  m.triangles = {};
  EXPECT_EQ(weld_vertices(m), 1U);
}

TEST(TriangleMesh, BoxVolumeIsTheProductOfItsEdges) {
  const TriangleMesh m = box_mesh({1, 2, 3});
  EXPECT_TRUE(is_closed(m));
  EXPECT_NEAR(signed_volume(m), 2.0 * 4.0 * 6.0, 1e-12);
}

TEST(TriangleMesh, ClassifyTurnsAnInsideOutMeshAround) {
  TriangleMesh m = box_mesh({1, 1, 1});
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_LT(signed_volume(m), 0);
  classify(m);
  EXPECT_TRUE(m.closed);
  EXPECT_NEAR(signed_volume(m), 8, 1e-12);
}

TEST(TriangleMesh, AMissingTriangleOrAFlippedOneMakesItOpen) {
  TriangleMesh m = box_mesh({1, 1, 1});
  m.triangles.pop_back();
  EXPECT_FALSE(is_closed(m));
  TriangleMesh f = box_mesh({1, 1, 1});
  std::swap(f.triangles[0][1], f.triangles[0][2]);  // one inconsistent triangle
  EXPECT_FALSE(is_closed(f));
  TriangleMesh three = box_mesh({1, 1, 1});  // an edge shared by a third triangle
  three.vertices.push_back({5, 5, 5});
  three.triangles.push_back({0, 2, 8});
  EXPECT_FALSE(is_closed(three));
}

TEST(TriangleMesh, ASheetWithItsBackIsNotClosed) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_TRUE(is_closed(m));  // every edge twice, in opposite directions
  classify(m);
  EXPECT_FALSE(m.closed);  // but no volume
}

// A vertex no triangle uses (left by a dropped zero-area triangle, say) plays no part: a cube
// with one 100 km away, or first in the list, is closed and turned outwards. Before, the far
// vertex set the extent against which the cube's volume was judged, and it came out open.
TEST(TriangleMesh, AnUnusedVertexFarOffLeavesAClosedMeshClosed) {
  for (const bool first : {false, true}) {
    SCOPED_TRACE(first ? "unused vertex first" : "unused vertex last");
    TriangleMesh m = box_mesh({1, 1, 1});
    for (auto& t : m.triangles) std::swap(t[1], t[2]);  // inside out, for classify to turn
    if (first) {
      m.vertices.insert(m.vertices.begin(), Vec3(1e5, 0, 0));
      for (auto& t : m.triangles) {
        for (int& k : t) ++k;
      }
    } else {
      m.vertices.emplace_back(1e5, 0, 0);
    }
    classify(m);
    EXPECT_TRUE(m.closed);
    EXPECT_NEAR(signed_volume(m), 8, 1e-9);
  }
}

TEST(TriangleMesh, DegenerateTrianglesAreDropped) {
  TriangleMesh m = box_mesh({1, 1, 1});
  m.vertices.push_back({0.5, -1, -1});           // on the edge 0-1
  m.triangles.push_back({0, 8, 1});              // collinear corners
  m.triangles.push_back({2, 2, 3});              // a repeated corner
  EXPECT_EQ(drop_degenerate_triangles(m), 2U);
  EXPECT_EQ(m.triangles.size(), 12U);
}

TEST(TriangleMesh, ValidationNamesTheProblem) {
  TriangleMesh empty;
  empty.source = "empty.obj";
  EXPECT_NE(error_of(empty).find("empty.obj: the mesh has no triangles"), std::string::npos);

  TriangleMesh nan = box_mesh({1, 1, 1});
  nan.source = "nan.obj";
  nan.vertices[3].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(nan).find("vertex 3 is (1, nan, -1); expected finite coordinates"),
            std::string::npos)
      << error_of(nan);

  TriangleMesh range = box_mesh({1, 1, 1});
  range.triangles[4][2] = 8;
  EXPECT_NE(error_of(range).find("triangle 4 refers to vertex 8; expected an index below 8"),
            std::string::npos);

  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}, {0, 0, 1}};
  EXPECT_NE(error_of(flat).find("all 2 triangles have zero area"), std::string::npos);

  TriangleMesh big = box_mesh({1, 1, 1});
  try {
    prepare(big, MeshLimits{10});
    ADD_FAILURE() << "12 triangles passed a limit of 10";
  } catch (const world::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the mesh has 12 triangles; expected at most 10"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace snookie::mesh
