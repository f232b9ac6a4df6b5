// The normal and Student t distributions against published table values.
#include <gtest/gtest.h>

#include <stdexcept>

#include "timing/distributions.hpp"

namespace texbench {

TEST(Distributions, NormalMatchesTables) {
  EXPECT_NEAR(normalCdf(0), 0.5, 1e-15);
  EXPECT_NEAR(normalCdf(1.959963985), 0.975, 1e-9);
  EXPECT_NEAR(normalQuantile(0.975), 1.959963985, 1e-8);
  EXPECT_NEAR(normalQuantile(0.05), -1.644853627, 1e-8);
  EXPECT_THROW(normalQuantile(1.0), std::invalid_argument);
}

TEST(Distributions, StudentTMatchesTables) {
  // Two-sided 95% critical values: 12.706 (1 df), 2.776 (4), 2.262 (9), 2.042 (30).
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 4), 2.7764451, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 9), 2.2621572, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 30), 2.0422725, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.999, 3), 10.2145319, 1e-5);
  EXPECT_NEAR(studentTCdf(0, 5), 0.5, 1e-15);
  EXPECT_NEAR(studentTCdf(2.0150484, 5), 0.95, 1e-7);
  EXPECT_NEAR(studentTCdf(-2.0150484, 5), 0.05, 1e-7);
  EXPECT_NEAR(studentTCdf(1.0, 1), 0.75, 1e-12) << "Cauchy: 1/2 + atan(1)/pi";
  EXPECT_NEAR(studentTCdf(2.5, 1e6), normalCdf(2.5), 1e-6) << "many degrees of freedom: the normal";
  EXPECT_GT(studentTCdf(1e5, 3), 1 - 1e-12);
  EXPECT_THROW(studentTCdf(1.0, 0), std::invalid_argument);
}

}  // namespace texbench
