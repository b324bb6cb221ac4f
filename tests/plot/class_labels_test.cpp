// The order in which the class labels try the orbits of a family.
#include "plot/class_labels.h"

#include <gtest/gtest.h>

#include <vector>

namespace gyrophase::plot {
namespace {

TEST(ClassLabels, OrbitsAreTriedFromTheMiddleOutwardLowerSideFirst) {
  using Order = std::vector<std::size_t>;
  EXPECT_EQ(MiddleFirstOrder(0), Order{});
  EXPECT_EQ(MiddleFirstOrder(1), (Order{0}));
  EXPECT_EQ(MiddleFirstOrder(2), (Order{1, 0}));
  EXPECT_EQ(MiddleFirstOrder(4), (Order{2, 1, 3, 0}));
  EXPECT_EQ(MiddleFirstOrder(5), (Order{2, 1, 3, 0, 4}));
}

}  // namespace
}  // namespace gyrophase::plot
