#include "planner/pointing_ray.h"

#include <gtest/gtest.h>

#include "sim/check.h"

namespace seeksim::planner {
namespace {

const PointingRay kRay = PointingRay::Make({0, 0, 0}, {2, 0, 0});  // along +x

TEST(PointingRayTest, SelectsTheObjectClosestToTheRayAheadOfTheFingertip) {
  const std::vector<WorldObject> objects = {
      {"bowl", {1.0, 0.30, 0}, {0.17, 0.17, 0.07}, true, "test"},
      {"mug", {1.0, 0.05, 0}, {0.08, 0.08, 0.10}, true, "test"},
      {"behind", {-1.0, 0.0, 0}, {0.1, 0.1, 0.1}, true, "test"},   // on the ray's line, but behind the finger
  };
  const std::optional<int> selected = SelectObject(kRay, objects, 0.1);
  ASSERT_TRUE(selected.has_value());
  EXPECT_EQ(objects[*selected].name, "mug");
  EXPECT_NEAR(DistanceToRay(kRay, objects[1].centre_B), 0.05, 1e-12);
  // Static objects (the microwave, the table) are never selected.
  std::vector<WorldObject> fixed = objects;
  fixed[1].movable = false;
  EXPECT_EQ(fixed[*SelectObject(kRay, fixed, 0.4)].name, "bowl");
  // Pointing at empty space: nothing within the threshold.
  EXPECT_FALSE(SelectObject(PointingRay::Make({0, 0, 0}, {0, -1, 0}), objects, 0.1).has_value());
}

TEST(PointingRayTest, MeetsTheTabletopAheadAndNeverBehindOrParallel) {
  const PointingRay down = PointingRay::Make({0.8, 0.3, 0.0}, {0, -1, -1});
  const std::optional<Eigen::Vector3d> hit = IntersectPlane(down, {0, 0, -0.18}, {0, 0, 1});
  ASSERT_TRUE(hit.has_value());
  EXPECT_TRUE(hit->isApprox(Eigen::Vector3d(0.8, 0.12, -0.18), 1e-12));
  EXPECT_FALSE(IntersectPlane(kRay, {0, 0, -0.18}, {0, 0, 1}).has_value());                                 // parallel
  EXPECT_FALSE(IntersectPlane(PointingRay::Make({0, 0, 0}, {0, 0, 1}), {0, 0, -0.18}, {0, 0, 1}).has_value());  // away
}

TEST(PointingRayTest, BadRaysAndThresholdsAreErrors) {
  EXPECT_THROW(PointingRay::Make({0, 0, 0}, {0, 0, 0}), Error);
  EXPECT_THROW(PointingRay::Make({NAN, 0, 0}, {1, 0, 0}), Error);
  EXPECT_THROW(SelectObject(kRay, {}, 0.0), Error);
}

}  // namespace
}  // namespace seeksim::planner
