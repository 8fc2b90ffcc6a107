// Welding, closedness, orientation and validation of triangle meshes.
#include "mesh/triangle_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "snookie/error.h"
#include "tests/support/shapes.h"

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
  } catch (const Error& e) {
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

// The edges leaving a vertex, in order of where they run, and those between two vertices by a
// search: every directed edge of an icosphere and of a disc whose centre has 300 triangles is
// listed once under its first vertex, between() finds exactly the edges a scan finds, and none
// where there is no edge.
TEST(TriangleMesh, OutgoingEdgesListEachEdgeOnceAndFindThoseBetweenTwoVertices) {
  TriangleMesh disc;
  disc.vertices.emplace_back(0, 0, 0);
  for (int i = 0; i < 300; ++i)
    disc.vertices.emplace_back(std::cos(i * 0.02), std::sin(i * 0.02), 0);
  for (int i = 0; i < 300; ++i) disc.triangles.push_back({0, 1 + i, 1 + (i + 1) % 300});
  for (const TriangleMesh& m : {icosphere(1.0, 2), disc}) {
    const OutgoingEdges e = outgoing_edges(m);
    ASSERT_EQ(e.end.size(), 3 * m.triangles.size());
    std::size_t found = 0;
    for (int v = 0; v < static_cast<int>(m.vertices.size()); ++v) {
      const auto v_ = static_cast<std::size_t>(v);
      EXPECT_TRUE(std::is_sorted(e.end.begin() + e.start[v_], e.end.begin() + e.start[v_ + 1]));
      for (const int w : {0, 1, 2, 150, 299, v}) {
        std::vector<int> scan;
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
          for (int k = 0; k < 3; ++k) {
            if (m.triangles[t][static_cast<std::size_t>(k)] == v &&
                m.triangles[t][static_cast<std::size_t>((k + 1) % 3)] == w) {
              scan.push_back(static_cast<int>(t));
            }
          }
        }
        const auto [first, last] = e.between(v, w);
        std::vector<int> got;
        for (int h = first; h < last; ++h) {
          EXPECT_EQ(e.end[static_cast<std::size_t>(h)], w);
          got.push_back(e.tri[static_cast<std::size_t>(h)]);
        }
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, scan) << "edges " << v << " -> " << w;
        found += got.size();
      }
    }
    EXPECT_GT(found, 0U);
  }
}

// Appends `part` moved by `offset` to `m`, inside out if asked; returns its first triangle.
std::size_t append(TriangleMesh& m, const TriangleMesh& part, const Vec3& offset,
                   bool inside_out = false) {
  const int base = static_cast<int>(m.vertices.size());
  const std::size_t first = m.triangles.size();
  for (const Vec3& v : part.vertices) m.vertices.push_back(v + offset);
  for (auto t : part.triangles) {
    if (inside_out) std::swap(t[1], t[2]);
    m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  return first;
}

// The signed volume of triangles [first, first + count) of `m`, a closed part of it.
double part_volume(const TriangleMesh& m, std::size_t first, std::size_t count) {
  TriangleMesh p;
  p.vertices = m.vertices;
  p.triangles.assign(m.triangles.begin() + static_cast<std::ptrdiff_t>(first),
                     m.triangles.begin() + static_cast<std::ptrdiff_t>(first + count));
  return signed_volume(p);
}

// Two separate cubes wound oppositely, of equal size (whose volumes cancelled, and the mesh
// came out open) and of different sizes (the smaller stayed inside out): each part is turned
// outwards on its own.
TEST(TriangleMesh, PartsWoundOppositelyEachFaceOutwards) {
  for (const double second : {1.0, 0.5}) {
    SCOPED_TRACE("second cube's half side " + std::to_string(second));
    TriangleMesh m;
    const std::size_t a = append(m, box_mesh({1, 1, 1}), Vec3::Zero());
    const std::size_t b =
        append(m, box_mesh(Vec3::Constant(second)), Vec3(5, 0, 0), /*inside_out=*/true);
    classify(m);
    ASSERT_TRUE(m.closed);
    EXPECT_NEAR(part_volume(m, a, 12), 8, 1e-12);
    EXPECT_NEAR(part_volume(m, b, 12), 8 * second * second * second, 1e-12);
  }
}

// A hollow cube (a wall between half sides 1 and 0.5) with a solid cube of half side 0.25 in
// its hollow, every part wound outwards in the file, or the hollow's wall already inwards: the
// outer wall faces out, the hollow's wall into the hollow, the solid inside it out. Inside
// parts are found by their corners' winding numbers; the signs of the query follow.
TEST(TriangleMesh, AHollowsInnerWallFacesTheHollowAndASolidInItFacesOut) {
  for (const bool inner_inwards : {false, true}) {
    SCOPED_TRACE(inner_inwards ? "hollow's wall wound inwards" : "every part wound outwards");
    TriangleMesh m;
    const std::size_t outer = append(m, box_mesh({1, 1, 1}), Vec3::Zero());
    const std::size_t wall = append(m, box_mesh(Vec3::Constant(0.5)), Vec3::Zero(), inner_inwards);
    const std::size_t core = append(m, box_mesh(Vec3::Constant(0.25)), Vec3::Zero());
    classify(m);
    ASSERT_TRUE(m.closed);
    EXPECT_NEAR(part_volume(m, outer, 12), 8, 1e-12);
    EXPECT_NEAR(part_volume(m, wall, 12), -1, 1e-12);
    EXPECT_NEAR(part_volume(m, core, 12), 0.125, 1e-12);
    // In the solid wall, in the hollow, in the core: inside, outside, inside (the winding
    // number of the whole mesh agrees: 1, 0, 1).
    EXPECT_NEAR(winding_number(m, Vec3(0.75, 0.1, 0)), 1, 1e-9);
    EXPECT_NEAR(winding_number(m, Vec3(0.4, 0.1, 0)), 0, 1e-9);
    EXPECT_NEAR(winding_number(m, Vec3(0.1, 0.1, 0)), 1, 1e-9);
  }
}

// Two cubes that overlap (an unmerged union, as modelling tools export one) hold neither each
// other: both face outwards, whichever way each was wound.
TEST(TriangleMesh, OverlappingPartsFaceOutwards) {
  for (const bool flip : {false, true}) {
    TriangleMesh m;
    const std::size_t a = append(m, box_mesh({1, 1, 1}), Vec3::Zero());
    const std::size_t b = append(m, box_mesh({1, 1, 1}), Vec3(1, 0.5, 0.25), flip);
    classify(m);
    ASSERT_TRUE(m.closed);
    EXPECT_NEAR(part_volume(m, a, 12), 8, 1e-12);
    EXPECT_NEAR(part_volume(m, b, 12), 8, 1e-12);
  }
}

// Many parts at once, each wound at random in the file: a solid ball (radius 10) with a
// spherical hollow (radius 8) holding 343 small balls, 125 small hollows in the solid between
// the two spheres' (no: in its wall, between radius 8 and 10), and a cloud of 1 000 cubes
// outside. By construction the small balls in the hollow are held by two parts and face
// outwards, the hollows in the wall by one and face into themselves, the cubes by none. The
// small balls' corners lie on grid lines of the big spheres' projections only by chance; the
// cubes are grid-aligned, so rays from their corners run through other cubes' edges.
TEST(TriangleMesh, ManyPartsEachFindTheirHolders) {
  std::mt19937_64 rng(11);
  std::bernoulli_distribution flip(0.5);
  TriangleMesh m;
  struct Expect {
    std::size_t first, count;
    double volume;  // signed, after classify
  };
  std::vector<Expect> expect;
  auto add = [&](const TriangleMesh& part, const Vec3& at, double volume) {
    expect.push_back({append(m, part, at, flip(rng)), part.triangles.size(), volume});
  };
  const TriangleMesh big = icosphere(10, 4), hollow = icosphere(8, 4), small = icosphere(0.3, 1);
  add(big, Vec3::Zero(), signed_volume(big));
  add(hollow, Vec3::Zero(), -signed_volume(hollow));
  for (int i = -3; i <= 3; ++i) {
    for (int j = -3; j <= 3; ++j) {
      for (int k = -3; k <= 3; ++k)
        add(small, Vec3(i, j, k) * 1.3 + Vec3(0.01, 0.02, 0.03), signed_volume(small));
    }
  }
  for (int i = 0; i < 125; ++i) {  // on a sphere of radius 9, in the wall
    const double z = -1 + (2 * i + 1) / 125.0, a = 2.39996 * i;
    const Vec3 at =
        9 * Vec3(std::sqrt(1 - z * z) * std::cos(a), std::sqrt(1 - z * z) * std::sin(a), z);
    add(small, at, -signed_volume(small));
  }
  const TriangleMesh cube = box_mesh(Vec3::Constant(0.25));
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      for (int k = 0; k < 10; ++k) add(cube, Vec3(20 + i, j, k) * 1.0, 0.125);
    }
  }
  classify(m);
  ASSERT_TRUE(m.closed);
  int wrong = 0;
  for (const Expect& e : expect)
    wrong +=
        std::abs(part_volume(m, e.first, e.count) - e.volume) > 1e-9 * std::abs(e.volume) + 1e-12;
  EXPECT_EQ(wrong, 0) << "of " << expect.size() << " parts";
}

// A sheet welded to its back beside a closed cube: the sheet has no inside, so neither has the
// mesh (before, the cube's volume kept it closed, and above the sheet was "inside").
TEST(TriangleMesh, ASheetWithItsBackBesideAClosedPartLeavesItOpen) {
  TriangleMesh m = box_mesh({1, 1, 1});
  const int s = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {{3, 0, 0}, {4, 0, 0}, {3, 1, 0}});
  m.triangles.push_back({s, s + 1, s + 2});
  m.triangles.push_back({s, s + 2, s + 1});
  ASSERT_TRUE(is_closed(m));
  classify(m);
  EXPECT_FALSE(m.closed);
}

// Closed meshes whose volume is tiny against the cube of their extent: two 1 cm cubes 1 km
// apart, and a box 1000 m long and 1 mm thick. Each part's volume is judged against its own
// tetrahedra, not against the extent (before, both came out open).
TEST(TriangleMesh, SmallPartsFarApartAndALongThinBoxAreClosed) {
  TriangleMesh pair;
  append(pair, box_mesh(Vec3::Constant(0.005)), Vec3::Zero(), true);
  append(pair, box_mesh(Vec3::Constant(0.005)), Vec3(1000, 0, 0));
  classify(pair);
  EXPECT_TRUE(pair.closed);
  EXPECT_NEAR(signed_volume(pair), 2e-6, 1e-15);
  TriangleMesh rod = box_mesh({500, 0.0005, 0.0005});
  classify(rod);
  EXPECT_TRUE(rod.closed);
  EXPECT_NEAR(signed_volume(rod), 1e-3, 1e-12);
}

TEST(TriangleMesh, DegenerateTrianglesAreDropped) {
  TriangleMesh m = box_mesh({1, 1, 1});
  m.vertices.push_back({0.5, -1, -1});  // on the edge 0-1
  m.triangles.push_back({0, 8, 1});     // collinear corners
  m.triangles.push_back({2, 2, 3});     // a repeated corner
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
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the mesh has 12 triangles; expected at most 10"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace snookie::mesh
