// Core orientation update (src_ice/core/orientation.h): a particle spun at constant omega.
#include "core/orientation.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace icedem;

namespace {
// quaternion after n steps of dt from the identity at constant spin w
void spin(const double *w, double dt, int n, double *q)
{
  q[0] = 1.0, q[1] = q[2] = q[3] = 0.0;
  for (int s = 0; s < n; s++) turn_by_spin(q, w, 0.5 * dt);
}

// largest component error against the exact rotation by |w| t about w/|w|: (cos(a/2), sin(a/2) n)
double error_after(const double *w, double t, int n)
{
  double q[4];
  spin(w, t / n, n, q);
  const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  const double a = wn * t;
  const double exact[4] = {std::cos(0.5 * a), std::sin(0.5 * a) * w[0] / wn, std::sin(0.5 * a) * w[1] / wn,
                           std::sin(0.5 * a) * w[2] / wn};
  double worst = 0.0;
  for (int k = 0; k < 4; k++) worst = std::fmax(worst, std::fabs(q[k] - exact[k]));
  return worst;
}
}    // namespace

// A spin about z (the 2D case) and an oblique one: after 2.5 turns the orientation is the exact
// rotation within the scheme's second-order error, which falls fourfold when dt halves.
TEST(Orientation, ConstantSpinConvergesAtSecondOrder)
{
  const double about_z[3] = {0.0, 0.0, 2.0};
  const double oblique[3] = {0.3, -1.1, 0.7};
  for (const double *w : {about_z, oblique}) {
    const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double t = 5.0 * M_PI / wn;    // 2.5 turns
    const double coarse = error_after(w, t, 400), fine = error_after(w, t, 800);
    EXPECT_LT(coarse, 1e-3);
    EXPECT_NEAR(coarse / fine, 4.0, 0.2);
  }
}

// every step renormalises: the quaternion stays a unit quaternion to round-off
TEST(Orientation, StaysUnit)
{
  const double w[3] = {3.0, 1.0, -2.0};
  double q[4];
  spin(w, 0.05, 10000, q);
  EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-14);
}
