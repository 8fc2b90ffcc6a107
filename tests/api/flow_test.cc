#include "snookie/flow.h"

#include <gtest/gtest.h>

#include <cmath>

#include "snookie/error.h"

namespace snookie {
namespace {

// Far from the wall the image flow at the nose is nearly uniform; a sphere answers a uniform
// stream with a slip of 3/2 of it, which the mirror model leaves out, so the mirror gives 2/3
// of the exact wall signal in the limit (to O(a/h); h = 41 at a 5 m gap).
TEST(FlowComparison, FarAwayTheMirrorGivesTwoThirdsOfTheWallSignal) {
  FlowComparisonOptions o;
  o.gaps = {5.0};
  o.incidences_deg = {0, 45, 90};
  const FlowComparison c = compare_flow_models(World(), o);
  ASSERT_EQ(c.points.size(), 3U);
  ASSERT_EQ(c.sensors.size(), 8U);
  for (const FlowComparisonPoint& p : c.points) {
    double mirror = 0, exact = 0;
    for (size_t i = 0; i < p.free.size(); ++i) {
      mirror += std::pow(p.mirror[i] - p.free[i], 2);
      exact += std::pow(p.exact[i] - p.free[i], 2);
    }
    EXPECT_NEAR(std::sqrt(mirror / exact), 2.0 / 3.0, 0.01) << p.incidence_deg;
  }
}

// The free readings are eq (7) of the free dipole: with V along the nose axis, a sensor at polar
// angle t from the direction of motion reads the slip (3/2) V sin(t) along its backward meridian.
TEST(FlowComparison, FreeReadingsAreTheFreeSpheresSlip) {
  FlowComparisonOptions o;
  o.gaps = {0.1};
  o.incidences_deg = {30};
  o.speed = 0.2;
  const FlowComparison c = compare_flow_models(World(), o);
  for (double vs : c.points[0].free) EXPECT_NEAR(vs, 1.5 * 0.2 * std::sin(M_PI / 4), 1e-12);
}

// The mirror model's added mass has a closed form: the free sphere's 1/2 plus what its image
// dipole's flow at the centre does, 1/2 [1 + (1/4) h^-3] moving normal to the wall and
// 1/2 [1 + (1/8) h^-3] along it. The exact flow's follows the series far away and exceeds both
// near the wall.
TEST(FlowComparison, AddedMassOfTheMirrorAndTheExactFlow) {
  const FlowComparison c = compare_flow_models(World());
  ASSERT_EQ(c.added_mass.size(), 7U);
  for (const AddedMassPoint& a : c.added_mass) {
    const double h3 = a.h * a.h * a.h;
    EXPECT_NEAR(a.mirror_normal, 0.5 * (1 + 0.25 / h3), 1e-12) << a.h;
    EXPECT_NEAR(a.mirror_parallel, 0.5 * (1 + 0.125 / h3), 1e-12) << a.h;
    EXPECT_GT(a.exact_normal, a.series_normal);
    EXPECT_GT(a.exact_parallel, a.series_parallel);
  }
  const AddedMassPoint& far = c.added_mass.back();  // h = 5
  EXPECT_NEAR(far.exact_normal, far.series_normal, 0.5 / std::pow(far.h, 6));
  EXPECT_NEAR(far.exact_parallel, far.series_parallel, 0.5 / std::pow(far.h, 6));
}

// The panel method on the nose sphere alone against the exact flow (independent methods):
// the wall's change of v_s agrees to the panels' accuracy; the hull's readings come with it.
TEST(FlowComparison, PanelMethodNoseSphereAgreesWithTheExactFlow) {
  FlowComparisonOptions o;
  o.gaps = {0.005, 0.1};
  o.incidences_deg = {30};
  o.hull = true;
  const FlowComparison c = compare_flow_models(World(), o);
  ASSERT_EQ(c.points.size(), 2U);
  EXPECT_TRUE(c.points[0].hull.empty());  // below hull_min_gap
  const FlowComparisonPoint& p = c.points[1];
  ASSERT_EQ(p.hull.size(), 8U);
  double err = 0, norm = 0;
  for (size_t i = 0; i < 8; ++i) {
    const double exact = p.exact[i] - p.free[i];
    const double panels = p.panel_sphere[i] - p.panel_sphere_free[i];
    err += std::pow(panels - exact, 2);
    norm += exact * exact;
    // The free stream at the sensors: (3/2) V sin 45 deg on the sphere, to the panels' accuracy.
    EXPECT_NEAR(p.panel_sphere_free[i], p.free[i], 0.01 * p.free[i]);
    EXPECT_NEAR(p.hull_free[i], p.free[i], 0.1 * p.free[i]);  // the hull's nose, a bit slower
  }
  EXPECT_LT(std::sqrt(err / norm), 0.1);
}

TEST(FlowComparison, BadOptionsThrowNamingTheKey) {
  const World w = World();
  FlowComparisonOptions o;
  o.gaps = {0.0};
  try {
    compare_flow_models(w, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "gaps");
  }
  o = {};
  o.incidences_deg = {91};
  EXPECT_THROW(compare_flow_models(w, o), Error);
  o = {};
  o.added_mass_h = {1.0};
  EXPECT_THROW(compare_flow_models(w, o), Error);
}

}  // namespace
}  // namespace snookie
