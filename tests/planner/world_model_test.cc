#include "planner/world_model.h"

#include <gtest/gtest.h>

#include "sim/check.h"

namespace seeksim::planner {
namespace {

TEST(WorldModelTest, TheSmallestAreaHoldingAPointWins) {
  WorldModel w;
  w.objects = {{"shelf", {1.6, -0.3, 0.0}, {0.4, 1.2, 1.2}, false, ""}, {"microwave", {1.6, -0.6, -0.4}, {0.34, 0.5, 0.28}, false, ""}};
  w.areas = {AreaOfObject(w.objects[0], "put away", 0.0), AreaOfObject(w.objects[1], "heat", 0.05)};
  EXPECT_EQ(w.AreaAt({1.6, -0.6, -0.18}), 1);
  EXPECT_EQ(w.AreaAt({1.6, 0.1, -0.18}), 0);
  EXPECT_FALSE(w.AreaAt({0.8, 0.0, -0.18}).has_value());
  // The margin grows the footprint: 0.17 + 0.05 from the microwave's centre.
  EXPECT_TRUE(w.areas[1].footprint.contains(Eigen::Vector2d(1.6 + 0.219, -0.6)));
  EXPECT_FALSE(w.areas[1].footprint.contains(Eigen::Vector2d(1.6 + 0.221, -0.6)));
  EXPECT_EQ(w.IndexOf("microwave"), 1);
  EXPECT_THROW(w.IndexOf("oven"), Error);
  EXPECT_NO_THROW(w.Validate());
}

TEST(WorldModelTest, InvalidModelsAreErrors) {
  WorldModel w;
  w.objects = {{"mug", {1, 0, 0}, {0.1, 0.1, 0.1}, true, ""}, {"mug", {1, 1, 0}, {0.1, 0.1, 0.1}, true, ""}};
  EXPECT_THROW(w.Validate(), Error);
  w.objects.pop_back();
  w.objects[0].centre_B.x() = NAN;
  EXPECT_THROW(w.Validate(), Error);
  w.objects[0].centre_B.x() = 1;
  w.table_normal_B.setZero();
  EXPECT_THROW(w.Validate(), Error);
  EXPECT_THROW(AreaOfObject(w.objects[0], "heat", -0.1), Error);
}

}  // namespace
}  // namespace seeksim::planner
