#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "timing/statistics.hpp"

namespace texbench {

TEST(Median, OddEvenAndUnsorted) {
  EXPECT_DOUBLE_EQ(median(std::vector<double>{3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{5}), 5.0);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{1, 1000, 2, 3, 4}), 3.0);  // robust to an outlier
}

TEST(Median, EmptyThrows) {
  EXPECT_THROW(median(std::vector<double>{}), std::invalid_argument);
}

}  // namespace texbench
