// The nearest-surface query on meshes against closed forms (a sphere, the box primitive) and
// against trying every triangle.
#include "mesh/mesh_query.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <tuple>
#include <vector>

#include "geometry/nearest_surface.h"
#include "mesh/segment_distance.h"
#include "tests/support/mesh_reference.h"
#include "tests/support/shapes.h"

namespace snookie::mesh {
namespace {

using math::Vec3;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::shared_ptr<const TriangleMesh> shared(TriangleMesh m) {
  return std::make_shared<const TriangleMesh>(std::move(m));
}

Vec3 uniform_in_box(std::mt19937_64& rng, const Vec3& lo, const Vec3& hi) {
  std::uniform_real_distribution<double> u(0, 1);
  return {lo.x() + u(rng) * (hi.x() - lo.x()), lo.y() + u(rng) * (hi.y() - lo.y()),
          lo.z() + u(rng) * (hi.z() - lo.z())};
}

// A lumpy closed mesh: an icosphere whose vertices move radially by a smooth function, so that
// it has concave and convex regions, edges and vertices of every kind.
TriangleMesh lumpy(int subdivisions) {
  TriangleMesh m = icosphere(1.0, subdivisions);
  for (Vec3& v : m.vertices) {
    v *= 1 + 0.25 * std::sin(3 * v.x()) * std::cos(4 * v.y()) + 0.15 * std::sin(5 * v.z());
  }
  return m;
}

TEST(ClosestPointOnTriangle, EachRegionGivesItsFeature) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const TrianglePoint face = closest_point_on_triangle({0.2, 0.3, 0.7}, a, b, c);
  EXPECT_EQ(face.feature, Feature::kFace);
  EXPECT_NEAR((face.point - Vec3(0.2, 0.3, 0)).norm(), 0, 1e-15);
  const TrianglePoint edge = closest_point_on_triangle({0.5, -2, 1}, a, b, c);
  EXPECT_EQ(edge.feature, Feature::kEdge);
  EXPECT_EQ(edge.index, 0);
  EXPECT_NEAR((edge.point - Vec3(0.5, 0, 0)).norm(), 0, 1e-15);
  const TrianglePoint hyp = closest_point_on_triangle({1, 1, -1}, a, b, c);
  EXPECT_EQ(hyp.feature, Feature::kEdge);
  EXPECT_EQ(hyp.index, 1);
  EXPECT_NEAR((hyp.point - Vec3(0.5, 0.5, 0)).norm(), 0, 1e-15);
  const TrianglePoint side = closest_point_on_triangle({-1, 0.25, 0}, a, b, c);
  EXPECT_EQ(side.feature, Feature::kEdge);
  EXPECT_EQ(side.index, 2);
  const TrianglePoint vc = closest_point_on_triangle({-1, 3, 0}, a, b, c);
  EXPECT_EQ(vc.feature, Feature::kVertex);
  EXPECT_EQ(vc.index, 2);
  EXPECT_EQ(closest_point_on_triangle({-1, -1, 5}, a, b, c).index, 0);
  EXPECT_EQ(closest_point_on_triangle({3, -1, 5}, a, b, c).index, 1);
}

// Both ways give each region's feature on a well-shaped triangle, and the same points at
// random places around random triangles.
TEST(ClosestPointOnTriangle, RegionsAndCandidatesAgreeOnWellShapedTriangles) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    if (is_sliver(a, b, c)) continue;
    const Vec3 p = 2 * Vec3(u(rng), u(rng), u(rng));
    const TrianglePoint r = closest_point_by_regions(p, a, b, c),
                        k = closest_point_by_candidates(p, a, b, c);
    ASSERT_NEAR((r.point - k.point).norm(), 0, 1e-12) << i;
    if ((r.point - k.point).norm() < 1e-14) {
      EXPECT_EQ(r.feature, k.feature) << i;
      EXPECT_EQ(r.index, k.index) << i;
    }
    ++compared;
  }
  EXPECT_GT(compared, 19000);
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  for (const auto& [p, feature, index] :
       std::vector<std::tuple<Vec3, Feature, int>>{{{0.2, 0.3, 0.7}, Feature::kFace, 0},
                                                   {{0.5, -2, 1}, Feature::kEdge, 0},
                                                   {{1, 1, -1}, Feature::kEdge, 1},
                                                   {{-1, 0.25, 0}, Feature::kEdge, 2},
                                                   {{-1, 3, 0}, Feature::kVertex, 2},
                                                   {{-1, -1, 5}, Feature::kVertex, 0},
                                                   {{3, -1, 5}, Feature::kVertex, 1}}) {
    const TrianglePoint k = closest_point_by_candidates(p, a, b, c);
    EXPECT_EQ(k.feature, feature) << p.transpose();
    EXPECT_EQ(k.index, index) << p.transpose();
  }
}

// On slivers (1 long, 1e-3 to 1e-12 wide, needles and flat ones, at random tilts), points on
// and near the triangle: the nearest point is on the triangle, and no farther from p than any
// of 2 000 points spread over the triangle nor than the nearest point of any edge (each found
// without the regions' cancellation); and it is at least the plane's distance, less what the
// plane's rounding allows. The regions' way alone put a point lying on a triangle 1e-9 wide
// 0.048 from it.
TEST(ClosestPointOnTriangle, SliversGiveTheNearestPoint) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0, 1);
  int regions_wrong = 0;
  for (int i = 0; i < 3000; ++i) {
    const double width = std::pow(10.0, -3 - 9 * u(rng));
    const math::Quat turn = math::quat_from_rpy(6 * u(rng), 6 * u(rng), 6 * u(rng));
    // A flat sliver (the third corner near the long edge) or a needle (a short base).
    const bool needle = i % 2 == 1;
    const Vec3 a = turn * Vec3(0, 0, 0), b = turn * (needle ? Vec3(1, 0, 0) : Vec3(1, 0, 0));
    const Vec3 c = turn * (needle ? Vec3(1, width, 0) : Vec3(u(rng), width, 0));
    ASSERT_TRUE(is_sliver(a, b, c));
    const double w1 = u(rng), w2 = (1 - w1) * u(rng);
    const Vec3 on = a + w1 * (b - a) + w2 * (c - a);
    const Vec3 p = on + turn * Vec3(0, width * (u(rng) - 0.5) * 4, 1e-3 * (u(rng) - 0.5) * (i % 3));
    const TrianglePoint got = closest_point_on_triangle(p, a, b, c);
    const double d = (p - got.point).norm();
    double best_sample = kInfinity;
    for (int s = 0; s < 2000; ++s) {
      const double s1 = u(rng), s2 = (1 - s1) * u(rng);
      best_sample = std::min(best_sample, (p - (a + s1 * (b - a) + s2 * (c - a))).norm());
    }
    EXPECT_LE(d, best_sample + 1e-15) << i;
    const Vec3* corners[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = *corners[(k + 1) % 3] - *corners[k];
      const double t = std::clamp((p - *corners[k]).dot(e) / e.squaredNorm(), 0.0, 1.0);
      EXPECT_LE(d, (p - (*corners[k] + t * e)).norm() + 1e-15) << i;
    }
    // The plane of a sliver is known only to a relative 1e-16 L / width from double corners, so
    // the face's projection may fall short of the plane by that much of the distance to it;
    // the plane itself from long double (5e-20 L / width).
    using LVec = Eigen::Matrix<long double, 3, 1>;
    const LVec la = a.cast<long double>(), lb = b.cast<long double>(), lc = c.cast<long double>();
    const LVec ln = (lb - la).cross(lc - la).normalized();
    const double plane = static_cast<double>(std::abs((p.cast<long double>() - la).dot(ln)));
    EXPECT_GE(d, plane - 1e-15 - 4e-16 / width) << i;
    regions_wrong += (p - closest_point_by_regions(p, a, b, c).point).norm() > d + 1e-9;
  }
  EXPECT_GT(regions_wrong, 10);  // the cases the regions' way gets wrong were among them
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0.5, 1e-9, 0), p(0.3, 0.2e-9, 0);
  EXPECT_LT((p - closest_point_on_triangle(p, a, b, c).point).norm(), 1e-15);
}

// A flattened, stretched icosphere (1000 × 1 × 0.001 m: triangles up to 1e6 times longer than
// wide): at 5 000 points near its surface (off a random face point along the face's normal by
// up to 0.3 mm, outwards and in), the sign is the winding number's and the distance brute
// force's. With the regions' way for every triangle in the tree's walk (brute force takes the
// candidates' way on slivers), distances here were off by up to 2e-11 m.
TEST(MeshQuery, SignsNearAFlatStretchedEllipsoidFollowTheWindingNumber) {
  TriangleMesh m = icosphere(1.0, 3);
  for (Vec3& v : m.vertices) v = v.cwiseProduct(Vec3(500, 0.5, 0.0005));
  classify(m);
  ASSERT_TRUE(m.closed);
  const auto mesh = shared(m);
  const MeshQuery q(mesh);
  int slivers = 0;
  for (const auto& t : mesh->triangles) {
    slivers += is_sliver(mesh->vertices[static_cast<size_t>(t[0])],
                         mesh->vertices[static_cast<size_t>(t[1])],
                         mesh->vertices[static_cast<size_t>(t[2])]);
  }
  EXPECT_GT(slivers, 100);
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(0, 1);
  int wrong = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto& t = mesh->triangles[rng() % mesh->triangles.size()];
    const Vec3 &a = mesh->vertices[static_cast<size_t>(t[0])],
               &b = mesh->vertices[static_cast<size_t>(t[1])],
               &c = mesh->vertices[static_cast<size_t>(t[2])];
    const double w1 = u(rng), w2 = (1 - w1) * u(rng);
    const Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 p = a + w1 * (b - a) + w2 * (c - a) + 3e-4 * (2 * u(rng) - 1) * n;
    const NearestPoint got = q.nearest(p);
    const bool inside = winding_number(*mesh, p) > 0.5;
    wrong += (got.distance < 0) != inside;
    EXPECT_NEAR(std::abs(got.distance), std::sqrt(smallest_distance2_brute_force(*mesh, p)), 1e-12);
  }
  EXPECT_EQ(wrong, 0);
}

TEST(MeshQuery, IcosphereMatchesTheSphereWithinItsTessellationError) {
  const double R = 0.8;
  const auto mesh = shared(icosphere(R, 4));
  const MeshQuery q(mesh);
  // The polyhedron lies between the sphere and the sphere shrunk by the largest gap between a
  // face's plane and the sphere; its normals turn from the radial by at most the angle a face
  // spans seen from the centre.
  const auto [gap, spread] = sphere_departure(*mesh, R);
  ASSERT_GT(gap, 0);
  ASSERT_LT(gap, 0.01 * R);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p = uniform_in_box(rng, Vec3::Constant(-2), Vec3::Constant(2));
    const double r = p.norm();
    if (std::abs(r - R) < 2 * gap || r < 0.2) continue;  // the sign flips within the gap
    const NearestPoint s = q.nearest(p);
    const double exact = r - R;
    EXPECT_LE(s.distance, exact + gap + 1e-12) << p.transpose();
    EXPECT_GE(s.distance, exact - 1e-12) << p.transpose();
    EXPECT_EQ(s.distance < 0, r < R);
    // Outside the normal points along the radius to within the face spread; inside, from a
    // point r below the surface, a face's normal seen from there turns by up to
    // spread·R/r more.
    const double allowed = spread * (r > R ? 1.0 : 1.0 + R / r);
    EXPECT_GE(s.normal.dot(p / r), std::cos(allowed) - 1e-12) << p.transpose();
    EXPECT_NEAR(s.point.norm(), R, gap + 1e-12);
  }
}

TEST(MeshQuery, CubeMeshEqualsTheBoxPrimitive) {
  const Vec3 h(0.3, 0.5, 0.8);
  TriangleMesh m = box_mesh(h);
  geometry::Box box;
  box.center = Vec3(1, -2, 0.5);
  box.rotation = math::quat_from_rpy(0.3, -0.7, 2.1);
  box.half_extents = h;
  const math::Mat3 R = box.rotation.toRotationMatrix();
  for (Vec3& v : m.vertices) v = box.center + R * v;
  const MeshQuery q(shared(std::move(m)));
  std::mt19937_64 rng(11);
  int inside = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec3 local = uniform_in_box(rng, -2.5 * h, 2.5 * h);
    const Vec3 p = box.center + R * local;
    const geometry::SurfacePoint want = geometry::nearest_surface(box, p);
    const NearestPoint got = q.nearest(p);
    EXPECT_NEAR(got.distance, want.distance, 1e-12) << local.transpose();
    // Inside, two faces can be nearly equally near: the point and normal are then either's.
    const Vec3 depth = h - local.cwiseAbs();
    Vec3 sorted = depth;
    std::sort(sorted.data(), sorted.data() + 3);
    const bool unique = want.distance > 0 || sorted[1] - sorted[0] > 1e-9;
    inside += want.distance < 0;
    if (!unique) continue;
    EXPECT_NEAR((got.point - want.point).norm(), 0, 1e-12) << local.transpose();
    EXPECT_NEAR((got.normal - want.normal).norm(), 0, 1e-12) << local.transpose();
  }
  EXPECT_GT(inside, 100);
}

TEST(MeshQuery, EqualsBruteForceAtTenThousandPointsInsideAndOutside) {
  const TriangleMesh m = lumpy(3);  // 1280 triangles
  TriangleMesh prepared = m;
  classify(prepared);
  ASSERT_TRUE(prepared.closed);
  const auto mesh = shared(prepared);
  const MeshQuery q(mesh);
  std::mt19937_64 rng(3);
  int inside = 0, outside = 0;
  int previous = -1;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 p = uniform_in_box(rng, Vec3::Constant(-1.6), Vec3::Constant(1.6));
    const NearestPoint ref = nearest_brute_force(*mesh, p);
    const NearestPoint got = q.nearest(p);
    ASSERT_NEAR(got.distance, ref.distance, 1e-12) << p.transpose();
    EXPECT_NEAR((got.point - ref.point).norm(), 0, 1e-12) << p.transpose();
    EXPECT_NEAR((got.normal - ref.normal).norm(), 0, 1e-9) << p.transpose();
    // Warm-started from the previous answer (a far-off triangle, here) gives the same.
    const NearestPoint warm = q.nearest(p, previous);
    EXPECT_EQ(warm.distance, got.distance);
    previous = got.triangle;
    (ref.distance < 0 ? inside : outside)++;
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

// Two cubes meeting corner to corner, the corner welded: a closed mesh of two parts whose
// vertex normals there cancel (the sum of the two fans' is zero, and the query at the corner
// returned the normal (0, 0, 0)). Each fan now keeps its own normal, and a point whose nearest
// feature is such a vertex is inside when inside either part. Exactly at the corner the
// distance is 0 and the normal a unit vector; at 4 000 points near it, inside either cube and
// outside both, the sign is the winding number's.
TEST(MeshQuery, PartsMeetingAtACornerGiveTheSignOfEither) {
  TriangleMesh m = box_mesh({1, 1, 1});
  for (Vec3& v : m.vertices) v += Vec3(1, 1, 1);  // corner (0, 0, 0)
  TriangleMesh other = box_mesh({1, 1, 1});
  const int base = static_cast<int>(m.vertices.size());
  for (const Vec3& v : other.vertices) m.vertices.push_back(v - Vec3(1, 1, 1));  // corner (0, 0, 0)
  for (const auto& t : other.triangles)
    m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  ASSERT_EQ(weld_vertices(m), 1U);
  classify(m);
  ASSERT_TRUE(m.closed);
  const auto mesh = shared(m);
  const MeshQuery q(mesh);
  std::mt19937_64 rng(31);
  int inside = 0, outside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec3 p = uniform_in_box(rng, Vec3::Constant(-0.3), Vec3::Constant(0.3));
    const NearestPoint got = q.nearest(p);
    const bool in = winding_number(*mesh, p) > 0.5;
    ASSERT_EQ(got.distance < 0, in) << p.transpose();
    EXPECT_NEAR(std::abs(got.distance), std::sqrt(smallest_distance2_brute_force(*mesh, p)), 1e-12);
    (in ? inside : outside)++;
  }
  EXPECT_GT(inside, 500);
  EXPECT_GT(outside, 2000);
  const NearestPoint at = q.nearest(Vec3::Zero());
  EXPECT_EQ(at.distance, 0);
  EXPECT_NEAR(at.normal.norm(), 1, 1e-12);
}

// Each face of `base` raised into a three-sided spike of `height` [m] along its normal: a
// closed mesh with sharp convex tips and edges, and concave valleys where the faces of `base`
// met.
TriangleMesh spiky(const TriangleMesh& base, double height) {
  TriangleMesh m;
  m.vertices = base.vertices;
  for (const auto& t : base.triangles) {
    const Vec3 &a = base.vertices[static_cast<size_t>(t[0])],
               &b = base.vertices[static_cast<size_t>(t[1])],
               &c = base.vertices[static_cast<size_t>(t[2])];
    const int apex = static_cast<int>(m.vertices.size());
    m.vertices.push_back((a + b + c) / 3 + height * (b - a).cross(c - a).normalized());
    m.triangles.push_back({t[0], t[1], apex});
    m.triangles.push_back({t[1], t[2], apex});
    m.triangles.push_back({t[2], t[0], apex});
  }
  classify(m);
  return m;
}

// The segment query against trying every triangle with the segment (closest_segment_triangle,
// whose own exactness tests/mesh/segment_distance_test.cc checks), on the lumpy mesh and the
// boulder-like spiky one: 5 000 segments of the hull's length (0.49 m) at random places and
// directions, outside, inside, across the surface. The distance is the brute force's; its
// sign is the winding number's at the segment's nearest point; a warm start gives the same.
TEST(MeshQuery, SegmentQueryEqualsBruteForceOverEveryTriangle) {
  for (const bool spikes : {false, true}) {
    TriangleMesh m = spikes ? spiky(icosphere(1.0, 2), 0.3) : lumpy(3);
    classify(m);
    ASSERT_TRUE(m.closed);
    const auto mesh = shared(m);
    const MeshQuery q(mesh);
    std::mt19937_64 rng(spikes ? 13 : 11);
    std::uniform_real_distribution<double> u(-1, 1);
    int inside = 0, outside = 0, across = 0, previous = -1;
    for (int i = 0; i < 5000; ++i) {
      const Vec3 mid = uniform_in_box(rng, Vec3::Constant(-1.7), Vec3::Constant(1.7));
      const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
      const Vec3 p0 = mid - 0.245 * dir, p1 = mid + 0.245 * dir;
      double ref2 = std::numeric_limits<double>::infinity();
      for (const auto& t : mesh->triangles) {
        const SegmentTrianglePoint sp = closest_segment_triangle(
            p0, p1, mesh->vertices[static_cast<size_t>(t[0])],
            mesh->vertices[static_cast<size_t>(t[1])], mesh->vertices[static_cast<size_t>(t[2])]);
        ref2 = std::min(ref2, sp.distance2);
      }
      const MeshQuery::SegmentNearest got = q.nearest_to_segment(p0, p1);
      ASSERT_EQ(std::abs(got.surface.distance), std::sqrt(ref2)) << mid.transpose();
      if (ref2 == 0) {
        ++across;
      } else {
        const bool in = winding_number(*mesh, p0 + got.s * (p1 - p0)) > 0.5;
        EXPECT_EQ(got.surface.distance < 0, in) << mid.transpose();
        (in ? inside : outside)++;
      }
      EXPECT_EQ(q.nearest_to_segment(p0, p1, previous).surface.distance, got.surface.distance);
      previous = got.surface.triangle;
    }
    EXPECT_GT(inside, 300);
    EXPECT_GT(outside, 1000);
    EXPECT_GT(across, 300);
  }
}

// The sign near sharp edges and corners, convex and concave, where the face normal of the
// nearest triangle is not enough (Bærentzen and Aanæs's point): at points near a regular
// tetrahedron's edges and corners (also with faces split unevenly around its corners), and
// near a spiked icosahedron's tips and valleys, the sign
// equals the winding number's (independent of the pseudo-normals), and the nearest surface
// point is brute force's. The points are chosen so that the face normal alone would get the
// sign wrong at many of them, which the test also counts, so that it covers those cases.
TEST(MeshQuery, SignNearSharpEdgesAndCornersFollowsTheWindingNumber) {
  TriangleMesh tetrahedron;
  tetrahedron.vertices = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  tetrahedron.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  classify(tetrahedron);
  // The same with two faces split at their centres into three: at their corners such a face
  // has two triangles, so only weighting each by its angle there keeps the corners' normals
  // where they were.
  TriangleMesh split = tetrahedron;
  for (const std::size_t f : {std::size_t{0}, std::size_t{3}}) {
    const auto t = split.triangles[f];
    const int centre = static_cast<int>(split.vertices.size());
    split.vertices.push_back((split.vertices[static_cast<size_t>(t[0])] +
                              split.vertices[static_cast<size_t>(t[1])] +
                              split.vertices[static_cast<size_t>(t[2])]) /
                             3);
    split.triangles[f] = {t[0], t[1], centre};
    split.triangles.push_back({t[1], t[2], centre});
    split.triangles.push_back({t[2], t[0], centre});
  }
  classify(split);
  struct Case {
    const char* what;
    TriangleMesh mesh;
  };
  const Case cases[] = {{"tetrahedron", tetrahedron},
                        {"tetrahedron with two faces split", split},
                        {"spiked icosahedron", spiky(icosphere(1, 0), 0.6)}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    ASSERT_TRUE(c.mesh.closed);
    // Every face faces outwards: a point just outside its centre is outside.
    ASSERT_NEAR(winding_number(c.mesh, 1.01 * c.mesh.vertices[0]), 0, 1e-9);
    const auto mesh = shared(c.mesh);
    const MeshQuery q(mesh);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0, 1), radius(0.002, 0.2);
    std::normal_distribution<double> g(0, 1);
    int inside = 0, outside = 0, face_rule_wrong = 0, off_face = 0;
    for (int i = 0; i < 10000; ++i) {
      // A point on a random edge (a corner when the fraction is 0), moved a random distance in
      // a random direction.
      const auto& t = mesh->triangles[static_cast<size_t>(rng() % mesh->triangles.size())];
      const int k = static_cast<int>(rng() % 3);
      const Vec3& a = mesh->vertices[static_cast<size_t>(t[static_cast<size_t>(k)])];
      const Vec3& b = mesh->vertices[static_cast<size_t>(t[static_cast<size_t>((k + 1) % 3)])];
      const double f = i % 4 == 0 ? 0.0 : u(rng);
      const Vec3 p = a + f * (b - a) + radius(rng) * Vec3(g(rng), g(rng), g(rng)).normalized();
      const double w = winding_number(*mesh, p);
      ASSERT_TRUE(std::abs(w) < 1e-6 || std::abs(w - 1) < 1e-6) << w;
      const bool truly_inside = w > 0.5;
      const NearestPoint got = q.nearest(p);
      const NearestPoint ref = nearest_brute_force(*mesh, p);
      EXPECT_NEAR(std::abs(got.distance), std::abs(ref.distance), 1e-12);
      EXPECT_EQ(got.distance < 0, truly_inside) << p.transpose() << " at " << got.distance;
      // The normal points from the surface towards the point outside, away from it inside.
      EXPECT_NEAR((got.point + got.distance * got.normal - p).norm(), 0, 1e-12);
      // What the nearest triangle's face normal alone would say.
      const auto& nt = mesh->triangles[static_cast<size_t>(got.triangle)];
      const Vec3 &x = mesh->vertices[static_cast<size_t>(nt[0])],
                 &y = mesh->vertices[static_cast<size_t>(nt[1])],
                 &z = mesh->vertices[static_cast<size_t>(nt[2])];
      const bool face_says_inside = (p - got.point).dot((y - x).cross(z - x)) < 0;
      if (face_says_inside != truly_inside) ++face_rule_wrong;
      if (closest_point_on_triangle(p, x, y, z).feature != Feature::kFace) ++off_face;
      (truly_inside ? inside : outside)++;
    }
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 1000);
    EXPECT_GT(off_face, 2000);        // nearest to an edge or a corner
    EXPECT_GT(face_rule_wrong, 150);  // where the face normal alone would fail
  }
}

TEST(MeshQuery, LargeTreeFindsTheSameSmallestDistanceAsBruteForce) {
  // 81 920 triangles: deep enough for many levels of nodes, and large enough that the normals
  // and half the tree are built on other threads. Points anywhere in the box and points just
  // off the surface, where boxes are nearly touched; the smallest squared distance is the same
  // number whichever triangle attains it.
  const auto mesh = shared(lumpy(6));
  const MeshQuery q(mesh);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    Vec3 p = uniform_in_box(rng, Vec3::Constant(-1.6), Vec3::Constant(1.6));
    if (i % 2 == 1) {
      const Vec3& v = mesh->vertices[static_cast<std::size_t>(i) * 37 % mesh->vertices.size()];
      p = v + 1e-4 * Vec3(u(rng), u(rng), u(rng));
    }
    const double best2 = smallest_distance2_brute_force(*mesh, p);
    const NearestPoint got = q.nearest(p);
    ASSERT_EQ(std::abs(got.distance), std::sqrt(best2)) << p.transpose();
    if (i < 40) {
      EXPECT_EQ(got.distance, nearest_brute_force(*mesh, p).distance) << p.transpose();
    }
  }
}

TEST(MeshQuery, OpenMeshGivesTheUnsignedDistanceAndFacesThePoint) {
  // The lumpy sphere with its top cap cut away: open, so no inside.
  TriangleMesh m = lumpy(3);
  std::erase_if(m.triangles, [&](const std::array<int, 3>& t) {
    return m.vertices[static_cast<std::size_t>(t[0])].z() > 0.5;
  });
  classify(m);
  ASSERT_FALSE(m.closed);
  const auto mesh = shared(m);
  const MeshQuery q(mesh);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p = uniform_in_box(rng, Vec3::Constant(-1.6), Vec3::Constant(1.6));
    const NearestPoint ref = nearest_brute_force(*mesh, p);
    const NearestPoint got = q.nearest(p);
    ASSERT_NEAR(got.distance, ref.distance, 1e-12);
    EXPECT_GE(got.distance, 0);
    EXPECT_NEAR((p - got.point).norm(), got.distance, 1e-12);
    if (got.distance > 1e-9) {
      EXPECT_NEAR((got.normal - (p - got.point) / got.distance).norm(), 0, 1e-12);
    }
  }
}

TEST(MeshQuery, BoundingSphereHoldsEveryVertex) {
  const TriangleMesh m = lumpy(2);
  const MeshQuery q(shared(m));
  for (const Vec3& v : m.vertices)
    EXPECT_LE((v - q.bounding_center()).norm(), q.bounding_radius() + 1e-15);
  EXPECT_GT(q.node_count(), 1U);
}

// A mesh whose extent overflows the tree's float box areas (a file with a few vertices near
// the float range, as a corrupted STL has): the surface-area heuristic finds no plane worth
// taking, and the build must still split and stay shallow. Found by the mesh fuzzer, which
// crashed the tree build ("deeper than its stack") with such an STL.
TEST(MeshQuery, ExtentsBeyondTheFloatAreaRangeStillBuildAndAnswerExactly) {
  for (const double far : {3e38, 1e25}) {
    TriangleMesh m = lumpy(2);  // 320 triangles about the origin
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(far, 0, 0);
    m.vertices.emplace_back(far, far, 0);
    m.vertices.emplace_back(-far, 0, far);
    m.triangles.push_back({base, base + 1, base + 2});
    const auto mesh = shared(m);
    const MeshQuery q(mesh);
    std::mt19937_64 rng(11);
    for (int i = 0; i < 500; ++i) {
      const Vec3 p = uniform_in_box(rng, Vec3::Constant(-1.6), Vec3::Constant(1.6));
      const NearestPoint ref = nearest_brute_force(*mesh, p);
      const NearestPoint got = q.nearest(p);
      ASSERT_NEAR(got.distance, ref.distance, 1e-12) << far << " " << p.transpose();
      EXPECT_NEAR((got.point - ref.point).norm(), 0, 1e-12) << far;
    }
  }
}

// A flat open square of n x n cells in the z = 0 plane, its inner vertices jittered in the
// plane so that no two triangles are alike.
TriangleMesh flat_grid(int n) {
  TriangleMesh m;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const bool inner = i > 0 && i < n && j > 0 && j < n;
      m.vertices.emplace_back((i + (inner ? jitter(rng) : 0)) / n - 0.5,
                              (j + (inner ? jitter(rng) : 0)) / n - 0.5, 0);
    }
  }
  auto at = [&](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

// The tree's bounds are float boxes, axis-aligned and oriented (an oriented box of a flat
// patch has no thickness at all), computed in float at query time: they must never exceed a
// true distance, or the nearest triangle would be pruned. Where rounding matters most — a
// flat mesh, a tiny one, one far from the origin — and at points where the distance is zero
// (vertices, points on faces), barely above the surface, and very far away (beyond the
// float range of a squared distance), the smallest squared distance must be brute force's,
// to the bit.
TEST(MeshQuery, FloatBoundsNeverPruneTheNearestTriangle) {
  struct Case {
    const char* name;
    bool flat;
    double scale;
    Vec3 offset;
  };
  const Case cases[] = {{"lumpy", false, 1, Vec3::Zero()},
                        {"flat", true, 1, Vec3::Zero()},
                        {"tiny lumpy", false, 1e-6, Vec3::Zero()},
                        {"lumpy far off", false, 1, Vec3(3e5, -2e5, 1e5)},
                        {"small flat far off", true, 0.01, Vec3(1e4, 1e4, -5e3)},
                        // At the loader's coordinate limit: the rounding of each corner less the
                        // mesh's centre (1e-7 m here) is as large as the triangles' spacing.
                        {"millimetre lumpy 1e9 m off", false, 1e-3, Vec3(1e9, -7e8, 3e8)},
                        {"millimetre flat 1e9 m off", true, 1e-3, Vec3(-6e8, 1e9, 2e8)},
                        // Meshes under 1e-17 m across, whose squared distances are subnormal
                        // floats (rounded absolutely, not relatively): 1e-18 to 1e-24 failed
                        // at 1 to 169 of their 3 000 points. At 1e-42 every bound is zero.
                        {"lumpy 1e-18 m", false, 1e-18, Vec3::Zero()},
                        {"lumpy 1e-21 m", false, 1e-21, Vec3::Zero()},
                        {"lumpy 1e-24 m", false, 1e-24, Vec3::Zero()},
                        {"flat 1e-22 m", true, 1e-22, Vec3::Zero()},
                        {"lumpy 1e-42 m", false, 1e-42, Vec3::Zero()}};
  for (const Case& c : cases) {
    TriangleMesh m = c.flat ? flat_grid(24) : lumpy(3);
    for (Vec3& v : m.vertices) v = c.offset + c.scale * v;
    classify(m);
    const auto mesh = shared(m);
    const MeshQuery q(mesh);
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(0, 1), s(-1, 1);
    std::vector<Vec3> points;
    for (int i = 0; i < 300; ++i) {
      const auto& t = m.triangles[static_cast<std::size_t>(i * 7) % m.triangles.size()];
      const Vec3& a = m.vertices[static_cast<std::size_t>(t[0])];
      const Vec3& b = m.vertices[static_cast<std::size_t>(t[1])];
      const Vec3& d = m.vertices[static_cast<std::size_t>(t[2])];
      const double x = u(rng), y = u(rng) * (1 - x);
      const Vec3 on_face = a + x * (b - a) + y * (d - a);
      const Vec3 dir = Vec3(s(rng), s(rng), s(rng)).normalized();
      points.push_back(a);                               // a vertex
      points.push_back(a + 1e-4 * c.scale * dir);        // near one, where the
      points.push_back(a + 1e-6 * c.scale * dir);        // triangles around it are
                                                         // nearly equally far
      points.push_back(on_face);                         // on a face
      points.push_back(on_face + 1e-9 * c.scale * dir);  // barely off it
      points.push_back(on_face + 1e-6 * c.scale * dir);
      points.push_back(c.offset + 1.6 * c.scale * Vec3(s(rng), s(rng), s(rng)));  // anywhere
      points.push_back(c.offset + 1e3 * c.scale * dir);                           // far
      points.push_back(1e20 * dir);  // beyond float squares
    }
    for (const Vec3& p : points) {
      const NearestPoint got = q.nearest(p);
      ASSERT_EQ((p - got.point).squaredNorm(), smallest_distance2_brute_force(m, p))
          << c.name << " at " << p.transpose();
    }
  }
}

// The bound a query without a hint starts from: never below the distance (or the nearest
// triangle could not be accepted), and, inside the mesh's box, within a cell's diagonal of
// it (p is within half a diagonal of its cell's centre, which is within the distance plus
// that of the surface). With about a cell per four triangles, a cell's edge is at most the
// cube root of the box's volume per cell (a flat mesh's grid is a square one: the square
// root of its area per cell), and the diagonal of such a cube bounds the cell's.
TEST(MeshQuery, DistanceBoundHoldsAndIsWithinACellOfTheDistance) {
  for (const bool flat : {false, true}) {
    TriangleMesh m = flat ? flat_grid(72) : lumpy(5);  // 10 368 / 20 480 triangles
    classify(m);
    const auto mesh = shared(m);
    const MeshQuery q(mesh);
    const Vec3 lo = q.bounds().lo, hi = q.bounds().hi;
    const double cells = static_cast<double>(m.triangles.size()) / 4;
    const Vec3 extent = (hi - lo).cwiseMax(1e-9);
    const double edge =
        flat ? std::sqrt(extent.x() * extent.y() / cells) : std::cbrt(extent.prod() / cells);
    const double diagonal = std::sqrt(3.0) * edge;
    std::mt19937_64 rng(31);
    double worst = 0;
    for (int i = 0; i < 4000; ++i) {
      const bool in_box = i % 4 != 0;
      // (Off a flat mesh's plane, too: its grid is a single layer, and the bound is as good.)
      const Vec3 off = flat ? Vec3(0, 0, 0.3) : Vec3::Zero();
      const Vec3 p = in_box ? uniform_in_box(rng, lo - off, hi + off)
                            : uniform_in_box(rng, 3 * lo - off, 3 * hi + off);
      const double d = std::sqrt(smallest_distance2_brute_force(m, p));
      const double bound = q.distance_bound(p);
      ASSERT_GE(bound, d) << (flat ? "flat" : "lumpy") << " at " << p.transpose();
      if (in_box) worst = std::max(worst, bound - d);
    }
    EXPECT_LE(worst, diagonal * (1 + 1e-6)) << (flat ? "flat" : "lumpy");
  }
}

// Far beyond a closed mesh, where squared distances of 1e33 cannot tell its faces apart, the
// point is outside whichever triangle wins the tie, and whatever the hint.
TEST(MeshQuery, FarPointsAreOutsideWhateverTheHint) {
  const auto mesh = shared(box_mesh(Vec3::Constant(1)));
  ASSERT_TRUE(mesh->closed);
  const MeshQuery q(mesh);
  std::mt19937_64 rng(8);
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 p = std::pow(10.0, 8 + i % 13) * Vec3(g(rng), g(rng), g(rng)).normalized();
    EXPECT_GT(q.nearest(p).distance, 0) << p.transpose();
    for (int hint = 0; hint < 12; ++hint)
      EXPECT_GT(q.nearest(p, hint).distance, 0) << p.transpose() << " hint " << hint;
  }
}

TEST(WindingNumber, IsOneInsideAndZeroOutside) {
  const TriangleMesh m = icosphere(1, 2);
  EXPECT_NEAR(winding_number(m, {0.1, 0.2, -0.3}), 1, 1e-9);
  EXPECT_NEAR(winding_number(m, {1.5, 0.2, -0.3}), 0, 1e-9);
}

}  // namespace
}  // namespace snookie::mesh
