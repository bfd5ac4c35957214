#include "localization/free_space.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace localization {
namespace {

// 5 x 5 cells of 0.1 m from (1, 2), all occupied but cell (2, 3): every
// uniform pose lies in x [1.2, 1.3), y [2.3, 2.4).
TEST(FreeSpace, UniformPosesLieInTheFreeCells) {
  auto map = std::make_shared<world::OccupancyGrid>(5, 5, 0.1, Eigen::Vector2d(1, 2), world::OccupancyGrid::kOccupied);
  map->set(2, 3, world::OccupancyGrid::kFree);
  const FreeSpace space(map);
  EXPECT_EQ(space.cell_count(), 1u);
  world::Mt19937_64 rng(3);
  for (int k = 0; k < 1000; ++k) {
    double x, y, theta;
    space.uniform_pose(rng, x, y, theta);
    ASSERT_GE(x, 1.2 - 1e-12);
    ASSERT_LT(x, 1.3 + 1e-12);
    ASSERT_GE(y, 2.3 - 1e-12);
    ASSERT_LT(y, 2.4 + 1e-12);
    ASSERT_GE(theta, -M_PI);
    ASSERT_LT(theta, M_PI);
  }
}

TEST(FreeSpace, NoMapOrNoFreeCellIsRefused) {
  EXPECT_THROW(FreeSpace(nullptr), std::invalid_argument);
  auto full = std::make_shared<world::OccupancyGrid>(4, 4, 0.1, Eigen::Vector2d(0, 0), world::OccupancyGrid::kOccupied);
  EXPECT_THROW(FreeSpace{full}, std::invalid_argument);
}

}  // namespace
}  // namespace localization
