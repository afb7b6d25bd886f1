// Unit tests of the composed floe contact law (src_ice/core/floe_contact.h) against closed forms.
#include "core/floe_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

using namespace icedem;

namespace {

FloeCoeff coeff(double K_Ic, double heal_tau = 0.0)
{
  FloeCoeff c;
  c.E = 1e9;
  c.ktr = tangential_stiffness_ratio(0.3);
  c.mu = 0.5;
  c.K_Ic = K_Ic;
  c.zeta = 0.0;
  c.rho_w = 1025.0;
  c.rho_i = 900.0;
  c.g = 9.81;
  c.heal_tau = heal_tau;
  return c;
}

// two floes of radius 50 m and thicknesses ha, hb, centres d apart along x, at rest
FloePair pair(double d, double ha = 1.0, double hb = 2.0)
{
  FloePair p;
  p.n = Vec3{1.0, 0.0, 0.0};
  p.r = d;
  p.ra = p.rb = 50.0;
  p.delta = 100.0 - d;
  p.ha = ha;
  p.hb = hb;
  p.meff = 1e6;
  return p;
}

}    // namespace

TEST(FloeContact, IntactContactIsElasticWithEtimesThinnerThickness)
{
  FloeHistory h;
  const auto out = floe_contact<true, false, false>(coeff(1e6), pair(100.0 - 1e-4), h, 0.01, true);
  EXPECT_FALSE(out.failed);
  EXPECT_NEAR(out.fn, 1e9 * 1.0 * 1e-4, 1e-9 * out.fn);    // 100 - (100 - 1e-4): round-off
  EXPECT_NEAR(out.energy, 0.5 * 1e9 * 1e-8, 1e-9);
}

TEST(FloeContact, FailsAtKicTimesThinnerThicknessToTheThreeHalves)
{
  // K_Ic h_min^1.5 = 1e5 N with h_min = 1 m: an overlap of 0.99e-4 m stays intact, 1.01e-4 fails
  FloeHistory below, above;
  EXPECT_FALSE((floe_contact<true, false, false>(coeff(1e5), pair(100.0 - 0.99e-4), below, 0.01,
                                                  true).failed));
  const auto fail = floe_contact<true, false, false>(coeff(1e5), pair(100.0 - 1.01e-4), above, 0.01, true);
  EXPECT_TRUE(fail.failed);
  EXPECT_TRUE(above.failed);
  // from the failing step on, the normal force is the slip surface's: sigma_n of the thinner
  // floe times the lens area, far below the intact strength
  const double sigma_n = 900.0 * 9.81 * 1.0 * (1.0 - 900.0 / 1025.0);
  EXPECT_NEAR(fail.fn, sigma_n * disc_overlap_area(50.0, 50.0, 100.0 - 1.01e-4), 1e-9);
  EXPECT_LT(fail.fn, 1e-3 * 1e5);
}

TEST(FloeContact, FailedContactGrowsItsRidgedArea)
{
  FloeHistory h;
  floe_contact<false, true, false>(coeff(1.0), pair(99.0), h, 0.01, true);
  ASSERT_TRUE(h.failed);
  const double a0 = h.area;
  const auto out = floe_contact<false, true, false>(coeff(1.0), pair(98.9), h, 0.01, true);
  // the thinner floe a (h = 1 m against 2 m) is the one that fails: it ridges all the growth
  EXPECT_NEAR(out.ridge_a, disc_overlap_area(50, 50, 98.9) - a0, 1e-9);
  EXPECT_EQ(out.ridge_b, 0.0);
  EXPECT_NEAR(h.area, disc_overlap_area(50, 50, 98.9), 1e-9);
}

TEST(FloeContact, ThinnerFloeRidgesWhicheverSideItIsOn)
{
  for (const auto &hab : {std::pair<double, double>{3.0, 0.5}, {1.0, 1.0}}) {
    FloeHistory h;
    floe_contact<false, true, false>(coeff(1.0), pair(99.0, hab.first, hab.second), h, 0.01, true);
    const auto out = floe_contact<false, true, false>(coeff(1.0), pair(98.9, hab.first, hab.second), h, 0.01, true);
    const double grow = disc_overlap_area(50, 50, 98.9) - disc_overlap_area(50, 50, 99.0);
    const double share_a = hab.first < hab.second ? 1.0 : hab.first > hab.second ? 0.0 : 0.5;
    EXPECT_NEAR(out.ridge_a, share_a * grow, 1e-9);
    EXPECT_NEAR(out.ridge_a + out.ridge_b, grow, 1e-9);    // all the growth is ridged, once
  }
}

TEST(FloeContact, WidthAndExponentSetTheFailureForce)
{
  // F_c = K_Ic w h_min^n: K_Ic = 1e5 N m^-(1+n) per metre of width, w = 3 m, h_min = 2 m, n = 1
  // gives 6e5 N, reached at an overlap of F_c / (E h_min) = 3e-4 m
  FloeCoeff c = coeff(1e5);
  c.width = 3.0;
  c.fail_exp = 1.0;
  FloeHistory below, above;
  EXPECT_FALSE((floe_contact<false, false, false>(c, pair(100.0 - 0.99 * 3e-4, 2.0, 4.0), below, 0.01,
                                                   true).failed));
  EXPECT_TRUE((floe_contact<false, false, false>(c, pair(100.0 - 1.01 * 3e-4, 2.0, 4.0), above, 0.01,
                                                  true).failed));
  EXPECT_NEAR(floe_failure_force(1e5, 2.0, 4.0, 1.5), 1e5 * std::pow(2.0, 1.5), 1e-9);
}

TEST(FloeContact, WithoutSofteningAFailedContactStaysPlasticAtTheFailureForce)
{
  FloeCoeff c = coeff(1e5);    // F_c = 1e5 N at h_min = 1 m
  c.soften = false;
  FloeHistory h;
  const auto fail = floe_contact<false, true, false>(c, pair(100.0 - 2e-4), h, 0.01, true);
  ASSERT_TRUE(fail.failed);
  EXPECT_NEAR(fail.fn, 1e5, 1e-9 * 1e5);    // capped at F_c, not dropped to the slip stress
  const auto on = floe_contact<false, true, false>(c, pair(100.0 - 0.1), h, 0.01, true);
  EXPECT_NEAR(on.fn, 1e5, 1e-9 * 1e5);    // pushed further: still F_c, the offset grows
  EXPECT_GT(on.ridge_a, 0.0);              // and the thinner floe ridges
  EXPECT_NEAR(h.delta_p, 0.1 - 1e5 / 1e9, 1e-12);
}

TEST(FloeContact, ZeroToughnessNeverFails)
{
  FloeHistory h;
  const auto out = floe_contact<true, true, false>(coeff(0.0), pair(90.0), h, 0.01, true);
  EXPECT_FALSE(out.failed);
  EXPECT_NEAR(out.fn, 1e9 * 10.0, 1e-6);
}

TEST(FloeContact, HealsBackToIntactAfterTau)
{
  const double tau = 0.05, dt = 0.01;
  FloeHistory h;
  floe_contact<false, false, true>(coeff(1.0, tau), pair(99.99), h, dt, true);
  ASSERT_TRUE(h.failed);
  int steps = 0;
  while (h.failed && steps < 100) {
    floe_contact<false, false, true>(coeff(1e12, tau), pair(99.99), h, dt, true);
    ++steps;
  }
  EXPECT_FALSE(h.failed);
  // the failing step counts as the first dt of healing: phi = t/tau reaches 1 at the 5th step after
  EXPECT_EQ(steps, 5);
}

TEST(FloeContact, ReadingTheHistoryRepeatsTheLastStepWhileHealing)
{
  // the setup of a continued run evaluates the last step again without advancing: while a failed
  // contact heals under a closing motion (the damped force presses on the healing cap), that must
  // give the last step's force, so the clock the history holds must be the one the step read
  const double tau = 0.05, dt = 0.01;
  FloeCoeff c = coeff(1e5, tau);
  c.zeta = 0.3;
  FloePair p = pair(99.99);
  p.dv = Vec3{-0.01, 0.0, 0.0};
  FloeHistory h;
  floe_contact<false, false, true>(c, p, h, dt, true);
  ASSERT_TRUE(h.failed);
  for (int step = 0; step < 3; ++step) {
    p.r -= 1e-4;
    p.delta += 1e-4;
    const auto last = floe_contact<false, false, true>(c, p, h, dt, true);
    ASSERT_TRUE(h.failed);
    const auto again = floe_contact<false, false, true>(c, p, h, dt, false);
    EXPECT_EQ(again.fn, last.fn) << "step " << step;
  }
}

TEST(FloeContact, WithoutAdvanceTheHistoryIsOnlyRead)
{
  FloeHistory h;
  const auto out = floe_contact<true, true, true>(coeff(1.0, 1.0), pair(99.0), h, 0.01, false);
  EXPECT_TRUE(out.failed);
  EXPECT_FALSE(h.failed);
  EXPECT_EQ(h.area, 0.0);
}
