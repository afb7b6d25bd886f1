// Unit tests of the time-step limits (src_ice/core/timestep.h): the amplification matrix of velocity
// Verlet with a dashpot on half-step velocities, and the discrete head-on impact it produces.
#include "core/buoyancy.h"
#include "core/contact.h"
#include "core/timestep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

using namespace icedem;

namespace {

// One step of the overlap x and the scaled rate u = dt v (v on the half step) of m x'' = -k x - c x':
// u' = (1 - G) u - W^2 x, x' = x + u', W = omega dt, G = gamma dt; this is the map velocity Verlet
// makes when the dashpot sees the half-step velocity. Its matrix is [[1-W^2, 1-G], [-W^2, 1-G]].
double spectral_radius(double w, double g)
{
  const double tr = 2.0 - w * w - g, det = 1.0 - g;
  const std::complex<double> root = std::sqrt(std::complex<double>(tr * tr - 4.0 * det, 0.0));
  return std::max(std::abs(0.5 * (tr + root)), std::abs(0.5 * (tr - root)));
}

// Restitution of a one-sided spring-dashpot impact under that map: the overlap is s u0 at the first step
// in contact (s in (0, 1], the onset phase); the contact ends at the first step with x <= 0.
double discrete_restitution(double w, double g, double s)
{
  double u = 1.0, x = s;
  for (int n = 0; n < 5000; n++) {    // a contact lasts pi/W steps, under 100 here
    if (x <= 0.0) return -u;
    u = (1.0 - g) * u - w * w * x;
    x += u;
  }
  return 0.0;    // overdamped: the overlap decays without ever reaching zero (no rebound)
}

// largest restitution over 400 onset phases, the contact mode at dt = frac * limit(omega, zeta)
template <class Limit> double worst_restitution(double zeta, double frac, Limit limit)
{
  const double omega = 3.0;
  const double dt = frac * limit(omega * omega, 2.0 * zeta * omega);
  double worst = 0.0;
  for (int k = 1; k <= 400; k++) worst = std::max(worst, discrete_restitution(omega * dt, 2.0 * zeta * omega * dt, k / 400.0));
  return worst;
}

}    // namespace

TEST(ContactTimestep, UndampedIsTwoOverOmega)
{
  EXPECT_DOUBLE_EQ(contact_critical_step(4.0, 0.0), 1.0);
}

// in damping-ratio form: omega dt <= min(2 (sqrt(1 + zeta^2) - zeta), 1 / (2 zeta)); the two meet at zeta^2 = 1/8
TEST(ContactTimestep, IsTheSmallerOfTheSustainedAndTheDashpotLimits)
{
  const double w = 3.0;
  for (double z : {0.1, 0.3, 0.5, 0.8, 0.99}) {
    const double expect = std::min(2.0 * (std::sqrt(1.0 + z * z) - z), 1.0 / (2.0 * z)) / w;
    EXPECT_NEAR(contact_critical_step(w * w, 2.0 * z * w), expect, 1e-14 * expect) << "zeta " << z;
  }
  const double zc = std::sqrt(0.125);
  EXPECT_NEAR(critical_step(w * w, 2.0 * zc * w), 1.0 / (2.0 * zc * w), 1e-14);
}

// just below the limit the map is stable (spectral radius <= 1) with det = 1 - G >= 0; just above,
// one of the two fails
TEST(ContactTimestep, BoundsTheAmplificationMatrix)
{
  const double w = 2.0;
  for (int k = 0; k < 100; k++) {
    const double z = 0.01 * k, g = 2.0 * z * w;
    const double dt = contact_critical_step(w * w, g);
    EXPECT_LE(spectral_radius(0.999 * w * dt, 0.999 * g * dt), 1.0 + 1e-12) << "zeta " << z;
    EXPECT_GE(1.0 - 0.999 * g * dt, 0.0) << "zeta " << z;
    const bool unstable = spectral_radius(1.01 * w * dt, 1.01 * g * dt) > 1.0;
    const bool reversing = 1.0 - 1.01 * g * dt < 0.0;
    EXPECT_TRUE(unstable || reversing) << "zeta " << z;
  }
}

// the onset step: at zero overlap the first step multiplies the approach speed by 1 - G, so for G > 1
// the dashpot alone sends the particles back with restitution G - 1, whatever the damping ratio
TEST(ContactTimestep, DashpotAloneReversesTheApproachBeyondTheLimit)
{
  EXPECT_NEAR(discrete_restitution(0.3, 1.6, 1e-9), 0.6, 1e-6);
  EXPECT_NEAR(discrete_restitution(0.3, 0.9, 1e-9), 0.0, 0.02);
}

// At zeta >= 0.5, where the dashpot term decides, no onset phase lets an impact gain energy at 0.99 of
// the limit. At the sustained-oscillator limit alone it does: restitution above 1 at zeta 0.6 and 0.9.
TEST(ContactTimestep, ImpactGainsNoEnergyBelowTheLimit)
{
  for (double z : {0.5, 0.6, 0.7, 0.8, 0.9, 0.99})
    EXPECT_LE(worst_restitution(z, 0.99, contact_critical_step), 1.0) << "zeta " << z;
  for (double z : {0.6, 0.9}) EXPECT_GT(worst_restitution(z, 0.9, critical_step), 1.05) << "zeta " << z;
}

// heave of a floating sphere: k = rho_w g pi r^2 at its centre, the largest over its heave range
TEST(HeaveTimestep, SphereAndDiscWaterplane)
{
  EXPECT_DOUBLE_EQ(waterplane_area_max(3, 2.0), kPi * 4.0);
  EXPECT_DOUBLE_EQ(waterplane_area_max(2, 2.0), 4.0);
  // the water-plane area is the derivative of the submerged measure, largest at h = r
  const double r = 0.7, h = 1e-6;
  for (int dim : {2, 3}) {
    const double slope = (submerged_measure(dim, r, r + h) - submerged_measure(dim, r, r - h)) / (2.0 * h);
    EXPECT_NEAR(slope, waterplane_area_max(dim, r), 1e-6) << "dimension " << dim;
    for (double d : {0.1, 0.5, 1.2}) {
      const double s = (submerged_measure(dim, r, d + h) - submerged_measure(dim, r, d - h)) / (2.0 * h);
      EXPECT_LT(s, waterplane_area_max(dim, r)) << "dimension " << dim << " depth " << d;
    }
  }
}
