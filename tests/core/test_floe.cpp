// Unit tests of the ice/floe laws (src_ice/core/floe.h) against closed forms.
#include "core/floe.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace icedem;

TEST(FloeLaw, NormalStiffnessIsEtimesThinnerFloe)
{
  EXPECT_DOUBLE_EQ(floe_normal_stiffness(2e9, 0.8, 1.5), 1.6e9);
}

TEST(FloeLaw, TangentialRatioOfObermayr)
{
  // k_t/k_n = 2(1-nu)/(2-nu): 1 at nu = 0, 2/3 at nu = 0.5
  EXPECT_DOUBLE_EQ(tangential_stiffness_ratio(0.0), 1.0);
  EXPECT_DOUBLE_EQ(tangential_stiffness_ratio(0.5), 2.0 / 3.0);
}

TEST(FloeLaw, CompressiveFailureExactlyAtThreshold)
{
  for (double h : {0.25, 1.0, 2.0, 3.7}) {
    const double fc = floe_failure_force(1.3e5, h, h + 1.0);
    EXPECT_NEAR(fc, 1.3e5 * std::pow(h, 1.5), 1e-9 * fc);
    // the criterion ||f|| >= F_c holds at F_c and not one ulp below
    const double below = std::nextafter(fc, 0.0);
    EXPECT_TRUE(fc >= floe_failure_force(1.3e5, h, h));
    EXPECT_FALSE(below >= floe_failure_force(1.3e5, h, h));
  }
}

TEST(FloeLaw, OverlapAreaLimits)
{
  EXPECT_DOUBLE_EQ(disc_overlap_area(1.0, 2.0, 3.0), 0.0);
  EXPECT_NEAR(disc_overlap_area(1.0, 2.0, 0.5), M_PI, 1e-15);
  // equal discs: A = 2 r^2 acos(d/2r) - (d/2) sqrt(4 r^2 - d^2)
  const double r = 1.5, d = 2.2;
  const double a = 2 * r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(4 * r * r - d * d);
  EXPECT_NEAR(disc_overlap_area(r, r, d), a, 1e-14);
}

TEST(FloeLaw, OverlapAreaMatchesNumericalIntegration)
{
  // unequal discs: midpoint-rule area of {|p| < r1, |p - (d,0)| < r2} on a fine grid
  const double r1 = 1.0, r2 = 0.6, d = 1.3;
  const int n = 2000;
  const double x0 = d - r2, x1 = r1, dx = (x1 - x0) / n;
  double area = 0.0;
  for (int k = 0; k < n; k++) {
    const double x = x0 + (k + 0.5) * dx;
    const double y1 = std::sqrt(std::max(0.0, r1 * r1 - x * x));
    const double y2 = std::sqrt(std::max(0.0, r2 * r2 - (x - d) * (x - d)));
    area += 2.0 * std::min(y1, y2) * dx;
  }
  EXPECT_NEAR(disc_overlap_area(r1, r2, d), area, 1e-5);
}

TEST(FloeLaw, ThinnerFloeTakesTheRidgedArea)
{
  EXPECT_EQ(ridge_share_a(0.5, 2.0), 1.0);
  EXPECT_EQ(ridge_share_a(2.0, 0.5), 0.0);
  EXPECT_EQ(ridge_share_a(1.0, 1.0), 0.5);
}

TEST(FloeLaw, SlipStressIsFreeboardWeight)
{
  // rho_i g h (1 - rho_i/rho_w) for the thinner floe
  EXPECT_NEAR(floe_slip_stress(1000.0, 900.0, 10.0, 2.0, 3.0), 900.0 * 10.0 * 2.0 * 0.1, 1e-9);
}

TEST(FloeLaw, RidgingConservesVolume)
{
  double r = 10.0, h = 1.0;
  const double v0 = M_PI * r * r * h;
  for (int k = 0; k < 1000; k++) ASSERT_TRUE(ridge_floe(0.05, r, h));
  EXPECT_NEAR(M_PI * r * r * h / v0, 1.0, 1e-13);
  EXPECT_NEAR(M_PI * r * r, M_PI * 100.0 - 50.0, 1e-9);
  double rs = 1.0, hs = 1.0;
  EXPECT_FALSE(ridge_floe(10.0, rs, hs));
  EXPECT_DOUBLE_EQ(rs, 1.0);
}

TEST(FloeLaw, HealingInterpolatesTheCap)
{
  EXPECT_DOUBLE_EQ(heal_fraction(5.0, 10.0), 0.5);
  EXPECT_DOUBLE_EQ(heal_fraction(50.0, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(heal_fraction(5.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(floe_post_failure_cap(0.25, 100.0, 500.0), 200.0);
}
