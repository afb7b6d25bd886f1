// Unit tests of the ice/contact laws (src_ice/core/contact.h) against closed forms.
#include "reference.h"
#include "core/contact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace icedem;

namespace {

// Head-on collision of two equal spheres under the linear spring-dashpot law, integrated with
// velocity Verlet (the integrator of fix nve/sphere) at dt = t_c/steps; returns the restitution.
double integrate_restitution(double zeta, int steps)
{
  const double k = 2.5e6, m1 = 400.0, m2 = 600.0, v0 = 1.0;
  const double meff = effective_mass(m1, m2);
  const double gamma = dashpot(zeta, k, meff);
  const double dt = contact_duration_linear(zeta, k, meff) / steps;
  double delta = 0.0, rate = v0;    // overlap and its rate (approach speed)
  auto force = [&](double d, double dd) { return k * d + gamma * dd; };
  double fn = force(delta, rate);
  while (true) {
    // relative acceleration of the overlap: -fn/m*
    const double half = rate - 0.5 * dt * fn / meff;
    delta += dt * half;
    if (delta < 0.0) return -half / v0;    // separated: velocity now constant
    fn = force(delta, half);
    rate = half - 0.5 * dt * fn / meff;
  }
}

}    // namespace

TEST(ContactLaw, NormalStiffnessIsEtimesEffectiveRadius)
{
  EXPECT_DOUBLE_EQ(effective_radius(0.5, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(block_normal_stiffness(1e9, 0.5, 0.5), 2.5e8);
  EXPECT_DOUBLE_EQ(block_normal_stiffness(1e9, 0.2, 0.3), 1e9 * 0.06 / 0.5);
}

TEST(ContactLaw, DashpotIsCriticalAtZetaOne)
{
  // gamma_c = 2 sqrt(k m): the critical damping of a linear oscillator
  EXPECT_DOUBLE_EQ(dashpot(1.0, 4.0, 9.0), 12.0);
  EXPECT_DOUBLE_EQ(dashpot(0.25, 4.0, 9.0), 3.0);
}

TEST(ContactLaw, RestitutionClosedForm)
{
  EXPECT_DOUBLE_EQ(restitution_linear(0.0), 1.0);
  EXPECT_NEAR(restitution_linear(0.75), 0.028375441745705, 1e-14);
  EXPECT_DOUBLE_EQ(restitution_linear(1.0), 0.0);
}

TEST(ContactLaw, IntegratedCollisionMatchesRestitutionWithinOnePercent)
{
  // 2000 steps per contact: velocity Verlet's first-order damping error is ~1e-3 relative
  for (double zeta : {0.0, 0.1, 0.3, 0.5, 0.75}) {
    const double e = integrate_restitution(zeta, 2000);
    EXPECT_NEAR(e / restitution_linear(zeta), 1.0, 0.01) << "zeta = " << zeta;
  }
}

TEST(ContactLaw, LensRadiusOfEqualSpheres)
{
  // equal spheres at distance d intersect in a circle of radius^2 = r^2 - (d/2)^2
  EXPECT_NEAR(contact_radius_sq(0.5, 0.5, 0.9), 0.25 - 0.45 * 0.45, 1e-15);
  // unequal: the circle lies on the radical plane; check a^2 from both spheres agrees
  const double r1 = 0.3, r2 = 0.7, d = 0.9;
  const double x1 = (d * d + r1 * r1 - r2 * r2) / (2 * d);
  EXPECT_NEAR(contact_radius_sq(r1, r2, d), r2 * r2 - (d - x1) * (d - x1), 1e-15);
  EXPECT_DOUBLE_EQ(contact_radius_sq(0.5, 0.5, 1.2), 0.0);
}

TEST(ContactLaw, PlasticCapLoadingAndElasticUnloading)
{
  const double k = 1e6, cap = 500.0;
  double delta_p = 0.0;
  bool on_cap = false;
  // elastic below the cap
  EXPECT_DOUBLE_EQ(plastic_normal(k, 2e-4, cap, delta_p, on_cap), 200.0);
  EXPECT_FALSE(on_cap);
  EXPECT_DOUBLE_EQ(delta_p, 0.0);
  // loading past the cap: force pinned at the cap, offset delta - cap/k
  EXPECT_DOUBLE_EQ(plastic_normal(k, 2e-3, cap, delta_p, on_cap), cap);
  EXPECT_TRUE(on_cap);
  EXPECT_NEAR(delta_p, 2e-3 - 5e-4, 1e-18);
  // unloading: elastic with slope k from the offset, zero at delta_p, never tensile
  EXPECT_NEAR(plastic_normal(k, 1.8e-3, cap, delta_p, on_cap), 300.0, 1e-9);
  EXPECT_FALSE(on_cap);
  EXPECT_DOUBLE_EQ(plastic_normal(k, 1.0e-3, cap, delta_p, on_cap), 0.0);
  EXPECT_NEAR(delta_p, 1.5e-3, 1e-18);    // unloading does not move the offset
  // the damped total never exceeds the cap and vanishes with the elastic part
  EXPECT_DOUBLE_EQ(capped_normal(400.0, 300.0, cap), cap);
  EXPECT_DOUBLE_EQ(capped_normal(400.0, -100.0, cap), 300.0);
  EXPECT_DOUBLE_EQ(capped_normal(0.0, 300.0, cap), 0.0);
}

TEST(ContactLaw, CoulombCapRescalesTheSpring)
{
  const double kt = 1e5, mu = 0.4, fn = 1000.0;
  const Vec3 vt{0.0, 0.0, 0.0};
  bool sliding = true;
  // below the cap: pure spring
  Vec3 xi{1e-3, 0.0, 0.0};
  Vec3 ft = coulomb_friction(xi, vt, kt, 0.0, mu, fn, sliding);
  EXPECT_FALSE(sliding);
  EXPECT_DOUBLE_EQ(ft.x, -100.0);
  // beyond the cap: |f_t| = mu fn exactly, spring shortened to |xi| = mu fn / kt, same direction
  xi = Vec3{3e-3, 4e-3, 0.0};
  ft = coulomb_friction(xi, vt, kt, 0.0, mu, fn, sliding);
  EXPECT_TRUE(sliding);
  EXPECT_NEAR(norm(ft), mu * fn, 1e-12);
  EXPECT_NEAR(norm(xi), mu * fn / kt, 1e-18);
  EXPECT_NEAR(xi.x / xi.y, 0.75, 1e-14);
  // with damping, the reset spring alone carries the capped force: -kt xi = ft
  const Vec3 v2{0.01, 0.0, 0.0};
  xi = Vec3{1e-2, 0.0, 0.0};
  ft = coulomb_friction(xi, v2, kt, 2e3, mu, fn, sliding);
  EXPECT_NEAR(-kt * xi.x, ft.x, 1e-9);
  EXPECT_NEAR(ft.x, -mu * fn, 1e-9);
}

TEST(ContactLaw, SlidingAgainstAStrongDashpotStoresNoMoreThanTheCoulombSpring)
{
  // a light contact (mu fn = 4 N) sliding at 0.1 m/s with a dashpot force of 1000 N: the spring
  // keeps at most (mu fn)^2/(2 kt), and when the slide slows to 1 mm/s in the same direction the
  // friction still opposes it (a spring holding the dashpot's 1000 N would push along the motion)
  const double kt = 1e5, gt = 1e4, mu = 0.4, fn = 10.0, dt = 1e-3;
  const Vec3 fast{0.1, 0.0, 0.0}, slow{1e-3, 0.0, 0.0};
  Vec3 xi{};
  bool sliding = false;
  for (int step = 0; step < 10; step++) {
    xi = xi + dt * fast;
    const Vec3 ft = coulomb_friction(xi, fast, kt, gt, mu, fn, sliding);
    EXPECT_TRUE(sliding);
    EXPECT_NEAR(ft.x, -mu * fn, 1e-12);
    EXPECT_LE(0.5 * kt * dot(xi, xi), (mu * fn) * (mu * fn) / (2.0 * kt) * (1.0 + 1e-12));
  }
  xi = xi + dt * slow;
  const Vec3 ft = coulomb_friction(xi, slow, kt, gt, mu, fn, sliding);
  EXPECT_LT(ft.x, 0.0);
}

TEST(ContactLaw, SpringRotationKeepsLengthInTangentPlane)
{
  const Vec3 n{0.0, 0.6, 0.8};
  const Vec3 xi{1.0, 1.0, 0.0};
  const Vec3 r = rotate_spring(xi, n);
  EXPECT_NEAR(dot(r, n), 0.0, 1e-15);
  EXPECT_NEAR(norm(r), norm(xi), 1e-15);
}

TEST(ContactLaw, TangentialVelocityOfRollingWithoutSlipIsZero)
{
  // sphere 1 (radius 1) rolls on a fixed sphere 2 along x: v = w x (r n), n = +z
  const Vec3 n{0.0, 0.0, 1.0};
  const Vec3 w1{0.0, 2.0, 0.0};
  const Vec3 dv = cross(w1, 1.0 * n);    // contact point of 1 at rest
  const Vec3 vt = tangential_velocity(dv, w1, Vec3{}, 1.0, 1.0, n);
  EXPECT_NEAR(norm(vt), 0.0, 1e-15);
  // pure sliding: tangential relative velocity equals dv
  const Vec3 slide = tangential_velocity(Vec3{0.3, 0.0, 0.2}, Vec3{}, Vec3{}, 1.0, 1.0, n);
  EXPECT_DOUBLE_EQ(slide.x, 0.3);
  EXPECT_DOUBLE_EQ(slide.z, 0.0);
}

TEST(ContactLaw, RollingTorqueOpposesRelativeSpin)
{
  const Vec3 m = rolling_torque(Vec3{0.0, 3.0, 0.0}, 0.1, 0.5, 200.0);
  EXPECT_DOUBLE_EQ(m.y, -0.1 * 0.5 * 200.0);
  EXPECT_DOUBLE_EQ(norm(rolling_torque(Vec3{}, 0.1, 0.5, 200.0)), 0.0);
}
