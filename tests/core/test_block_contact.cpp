// Unit tests of the composed ice-block contact law (src_ice/core/block_contact.h) against
// closed forms.
#include "core/block_contact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace icedem;

namespace {

BlockCoeff coeff(double mu, double sigma_p, double zeta, double mu_roll = 0.0)
{
  BlockCoeff c;
  c.E = 1e7;
  c.ktr = tangential_stiffness_ratio(0.3);
  c.sqrt_ktr = std::sqrt(c.ktr);
  c.mu = mu;
  c.sigma_p = sigma_p;
  c.zeta = zeta;
  c.mu_roll = mu_roll;
  return c;
}

// two spheres of radius r, centres d apart along x (a at +x), a moving at vx relative to b
BlockPair pair(double r, double d, double vx = 0.0, double depth_2d = 0.0)
{
  BlockPair p;
  p.n = Vec3{1.0, 0.0, 0.0};
  p.rsq = d * d;
  p.rinv = 1.0 / d;
  p.ra = p.rb = r;
  p.delta = 2.0 * r - d;
  p.depth_2d = depth_2d;
  p.dv = Vec3{vx, 0.0, 0.0};
  p.meff = 100.0;
  return p;
}

}    // namespace

TEST(BlockContact, ElasticNormalForceAndEnergy)
{
  const BlockCoeff c = coeff(0.0, 0.0, 0.3);
  BlockHistory h;
  const BlockPair p = pair(0.5, 0.99, -0.2);    // approaching at 0.2 m/s
  const auto out = block_contact<false, false, false>(c, p, h, 1e-4, true);
  const double kn = 1e7 * 0.25, gn = 2.0 * 0.3 * std::sqrt(kn * 100.0);
  EXPECT_NEAR(out.fn, kn * 0.01 + gn * 0.2, 1e-9);
  EXPECT_DOUBLE_EQ(out.f.x, out.fn);
  EXPECT_NEAR(out.energy, 0.5 * kn * 1e-4, 1e-12);
}

TEST(BlockContact, PlasticCapIsSigmaPTimesTheLensDisc)
{
  const double sigma_p = 2e5, r = 0.5, d = 0.95;
  const BlockCoeff c = coeff(0.0, sigma_p, 0.0);
  BlockHistory h;
  const auto out = block_contact<false, true, false>(c, pair(r, d), h, 1e-4, true);
  const double a_sq = r * r - 0.25 * d * d;    // equal spheres: x = d/2
  EXPECT_TRUE(out.on_cap);
  EXPECT_NEAR(out.fn, sigma_p * kPi * a_sq, 1e-9);
  // the offset moved so that the elastic part is the cap
  const double kn = 1e7 * 0.25;
  EXPECT_NEAR(h.delta_p, (2 * r - d) - sigma_p * kPi * a_sq / kn, 1e-15);
  // unloading by 1 mm is elastic from the offset
  const auto back = block_contact<false, true, false>(c, pair(r, d + 1e-3), h, 1e-4, true);
  EXPECT_FALSE(back.on_cap);
  EXPECT_NEAR(back.fn, kn * ((2 * r - d - 1e-3) - h.delta_p), 1e-9);
}

TEST(BlockContact, TwoDimensionalCapIsPerDepth)
{
  // 2D (vertical section): A = chord x depth, so the cap scales with the depth given
  const double sigma_p = 2e5, r = 0.5, d = 0.95;
  const BlockCoeff c = coeff(0.0, sigma_p, 0.0);
  BlockHistory h1, h2;
  const auto one = block_contact<false, true, false>(c, pair(r, d, 0.0, 1.0), h1, 1e-4, true);
  const auto two = block_contact<false, true, false>(c, pair(r, d, 0.0, 2.0), h2, 1e-4, true);
  const double chord = 2.0 * std::sqrt(r * r - 0.25 * d * d);
  EXPECT_NEAR(one.fn, sigma_p * chord * 1.0, 1e-9);
  EXPECT_NEAR(two.fn, 2.0 * one.fn, 1e-9);
}

TEST(BlockContact, FrictionSticksThenSlidesOnTheCoulombCone)
{
  const BlockCoeff c = coeff(0.5, 0.0, 0.0);
  BlockHistory h;
  BlockPair p = pair(0.5, 0.99);
  p.dv = Vec3{0.0, 1e-3, 0.0};    // tangential sliding velocity along y
  const double dt = 1e-3, kn = 1e7 * 0.25, kt = c.ktr * kn;
  const auto stick = block_contact<true, false, false>(c, p, h, dt, true);
  EXPECT_FALSE(stick.sliding);
  EXPECT_NEAR(stick.f.y, -kt * dt * 1e-3, 1e-12);          // spring of dt v_t, no damping
  EXPECT_NEAR(h.xi.y, dt * 1e-3, 1e-18);
  EXPECT_NEAR(stick.torque_a.z, -0.5 * stick.f.y, 1e-12);   // lever arm r_a about z: -r (n x f_t)
  p.dv = Vec3{0.0, 100.0, 0.0};
  const auto slide = block_contact<true, false, false>(c, p, h, dt, true);
  EXPECT_TRUE(slide.sliding);
  EXPECT_NEAR(std::fabs(slide.f.y), 0.5 * slide.fn, 1e-9);
  EXPECT_NEAR(kt * std::fabs(h.xi.y), 0.5 * slide.fn, 1e-9);    // the spring was reset onto it
}

TEST(BlockContact, WithoutAdvanceTheHistoryIsOnlyRead)
{
  const BlockCoeff c = coeff(0.5, 2e5, 0.3);
  BlockHistory h;
  h.xi = Vec3{0.0, 1e-6, 0.0};
  h.delta_p = 1e-3;
  BlockPair p = pair(0.5, 0.95, 0.0);
  p.dv = Vec3{0.0, 0.5, 0.0};
  block_contact<true, true, false>(c, p, h, 1e-3, false);
  EXPECT_EQ(h.xi.y, 1e-6);
  EXPECT_EQ(h.delta_p, 1e-3);
}

TEST(BlockContact, RollingTorqueOpposesTheRelativeSpin)
{
  const BlockCoeff c = coeff(0.0, 0.0, 0.0, 0.05);
  BlockHistory h;
  BlockPair p = pair(0.5, 0.99);
  p.wa = Vec3{0.0, 0.0, 2.0};
  const auto out = block_contact<false, false, true>(c, p, h, 1e-3, true);
  EXPECT_NEAR(out.torque_a.z, -0.05 * 0.25 * out.fn, 1e-12);
  EXPECT_NEAR(out.torque_b.z, 0.05 * 0.25 * out.fn, 1e-12);
}

TEST(BlockContact, IntactCoreCarriesTheLoadBeyondTheCrushableOverlap)
{
  // cap sigma_p pi a^2 stays small; beyond delta_c = core d_min the force is k_n (delta - delta_c)
  BlockCoeff c = coeff(0.0, 2e5, 0.0);
  c.core = 0.1;
  const double r = 0.5, kn = 1e7 * 0.25, delta_c = 0.1 * 1.0;
  BlockHistory h;
  // at 5 % overlap the cap rules (the core is not reached)
  const auto crush = block_contact<false, true, false, true>(c, pair(r, 0.95), h, 1e-4, true);
  EXPECT_TRUE(crush.on_cap);
  EXPECT_FALSE(crush.on_core);
  // at 20 % the core: f = k_n (0.2 - 0.1)
  const auto core = block_contact<false, true, false, true>(c, pair(r, 0.80), h, 1e-4, true);
  EXPECT_TRUE(core.on_core);
  EXPECT_NEAR(core.fn, kn * (0.2 - delta_c), 1e-6);
  EXPECT_NEAR(core.energy, 0.5 * kn * 0.01, 1e-9);
  // without the core the same overlap carries only the cap
  BlockHistory h2;
  const auto capped = block_contact<false, true, false, false>(c, pair(r, 0.80), h2, 1e-4, true);
  EXPECT_NEAR(capped.fn, 2e5 * kPi * (r * r - 0.16), 1e-6);    // the lens cap alone
  EXPECT_LT(capped.fn, 0.25 * core.fn);
}
