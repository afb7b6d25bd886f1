// The run guard's criteria (src_ice/core/guard.h): non-finite detection, overlap fraction, and
// the runaway kinetic-energy criterion.
#include "core/guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace icedem;

TEST(GuardNonFinite, FindsNanAndInfOnly)
{
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(non_finite(inf));
  EXPECT_TRUE(non_finite(-inf));
  EXPECT_TRUE(non_finite(nan));
  for (double v : {0.0, -0.0, 1.0, -1e308, 1e308, std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::denorm_min()})
    EXPECT_FALSE(non_finite(v)) << v;
  std::vector<double> a(101, 1.5);
  EXPECT_FALSE(any_non_finite(a.data(), static_cast<long>(a.size())));
  a[57] = -inf;
  EXPECT_TRUE(any_non_finite(a.data(), static_cast<long>(a.size())));
  a[57] = nan;
  EXPECT_TRUE(any_non_finite(a.data(), static_cast<long>(a.size())));
  EXPECT_FALSE(any_non_finite(a.data(), 57));    // the bad value is outside the range
}

TEST(GuardOverlap, FractionOfTheSmallerRadius)
{
  EXPECT_DOUBLE_EQ(overlap_fraction(1.0, 0.5, 1.0), 1.0);    // the small centre on the big surface
  EXPECT_DOUBLE_EQ(overlap_fraction(0.5, 0.5, 1.0), 0.0);    // touching
  EXPECT_DOUBLE_EQ(overlap_fraction(0.5, 0.5, 0.0), 2.0);    // centres coincide
}

namespace {
EnergySample sample(double ke, double u, double w)
{
  EnergySample s;
  s.ke = ke;
  s.u = u;
  s.w_ext = w;
  return s;
}
}    // namespace

TEST(GuardRunaway, GrowthPaidByWorkIsNoRunaway)
{
  const RunawayLimits lim;    // N = 10, f = 0.5
  // a push: KE 1 -> 100, the driver did 99 of work
  EXPECT_FALSE(runaway(sample(1.0, 0.0, 0.0), sample(100.0, 0.0, 99.0), lim));
  // stored energy released: U 500 -> 401
  EXPECT_FALSE(runaway(sample(1.0, 500.0, 0.0), sample(100.0, 401.0, 0.0), lim));
  // damping dissipated part of the work: a negative unexplained energy
  EXPECT_LT(unexplained_energy(sample(1.0, 0.0, 0.0), sample(50.0, 0.0, 99.0)), 0.0);
}

TEST(GuardRunaway, UnpaidGrowthIsRunaway)
{
  const RunawayLimits lim;
  EXPECT_TRUE(runaway(sample(1.0, 10.0, 0.0), sample(100.0, 10.0, 0.0), lim));
  // the stored energy grew as well: still nothing pays
  EXPECT_TRUE(runaway(sample(1.0, 10.0, 0.0), sample(100.0, 300.0, 0.0), lim));
  // exactly at the threshold: half of the gain explained is not enough to stop
  EXPECT_FALSE(runaway(sample(1.0, 0.0, 0.0), sample(101.0, 0.0, 50.0), lim));
  EXPECT_TRUE(runaway(sample(1.0, 0.0, 0.0), sample(101.0, 0.0, 49.0), lim));
}

TEST(GuardRunaway, GrowthMustExceedNTimesTheFlooredReference)
{
  RunawayLimits lim;
  // unexplained, but only 9-fold
  EXPECT_FALSE(runaway(sample(1.0, 0.0, 0.0), sample(9.0, 0.0, 0.0), lim));
  // growth from rest is measured against ke_min ...
  lim.ke_min = 1.0;
  EXPECT_FALSE(runaway(sample(0.0, 0.0, 0.0), sample(9.0, 0.0, 0.0), lim));
  EXPECT_TRUE(runaway(sample(0.0, 0.0, 0.0), sample(11.0, 0.0, 0.0), lim));
  // ... and against u_frac of the stored energy (round-off of a loaded system at rest)
  lim.ke_min = 0.0;
  EXPECT_DOUBLE_EQ(runaway_reference(sample(1e-12, 1e6, 0.0), lim), 1e3);
  EXPECT_FALSE(runaway(sample(1e-12, 1e6, 0.0), sample(5e3, 1e6, 0.0), lim));
  EXPECT_TRUE(growth_suspect(2e4, 1e-12, 1e6, lim));
  EXPECT_FALSE(growth_suspect(5e3, 1e-12, 1e6, lim));
}
