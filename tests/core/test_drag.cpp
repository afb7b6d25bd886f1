// Core drag laws (src_ice/core/drag.h): projected areas and the implicit update.
#include "reference.h"
#include "core/drag.h"
#include "core/drag_particle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace icedem;

namespace {
// Monte-Carlo-free reference for the 3D shadow: for each lateral offset eta, the set of zeta whose
// line along the flow meets the cap is found on a fine grid; area by midpoint sums (error ~ 1/n).
double shadow_area_grid(double r, double h, double theta, int n = 1500)
{
  const double t = r - h, s = std::sin(theta), c = std::cos(theta);
  double area = 0.0;
  const double d = 2.0 * r / n;
  for (int i = 0; i < n; ++i) {
    const double eta = -r + (i + 0.5) * d;
    for (int j = 0; j < n; ++j) {
      const double zeta = -r + (j + 0.5) * d;
      const double q2 = eta * eta + zeta * zeta;
      if (q2 > r * r) continue;
      // lowest point of the chord through (eta, zeta) along the flow, in height above the centre
      const double zmin = zeta * s - std::fabs(c) * std::sqrt(r * r - q2);
      if (zmin <= -t) area += d * d;
    }
  }
  return area;
}
}    // namespace

TEST(Drag, ProjectedAreaLimits3D)
{
  const double r = 0.5;
  for (double h : {0.0, 0.1, 0.5, 0.8, 1.0}) {
    EXPECT_NEAR(cap_projected_area(r, h, 1.0, 0.0), segment_area(r, h), 1e-14);     // horizontal flow
    EXPECT_NEAR(cap_projected_area(r, h, 0.0, 1.0), cap_area_vertical(r, h), 1e-14);  // vertical flow
  }
  // hemisphere at angle theta: pi r^2 (1 + |cos theta|) / 2
  for (double th : {0.2, 0.7, 1.2})
    EXPECT_NEAR(cap_projected_area(r, r, std::sin(th), std::cos(th)), 0.5 * kPi * r * r * (1 + std::cos(th)), 1e-14);
  // full sphere from any direction: pi r^2; dry: 0
  EXPECT_NEAR(cap_projected_area(r, 2 * r, 0.6, 0.8), kPi * r * r, 1e-14);
  EXPECT_EQ(cap_projected_area(r, 0.0, 0.6, 0.8), 0.0);
}

TEST(Drag, ProjectedAreaMatchesShadowGrid3D)
{
  // the closed form against a direct 1500^2 raster of the shadow; raster error ~ perimeter * d / area < 0.5 %
  const double r = 1.0;
  for (double h : {0.1, 0.5, 1.3, 1.9})
    for (double th : {0.3, 0.8, 1.3}) {
      const double want = shadow_area_grid(r, h, th);
      EXPECT_NEAR(cap_projected_area(r, h, std::sin(th), std::cos(th)) / want, 1.0, 5e-3) << h << " " << th;
    }
}

TEST(Drag, ProjectedWidth2D)
{
  const double r = 0.5;
  for (double h : {0.0, 0.2, 0.5, 0.7, 1.0}) {
    EXPECT_NEAR(segment_projected_width(r, h, 1.0, 0.0), h, 1e-14);                                  // chord = depth
    const double w = h <= r ? 2 * std::sqrt(h * (2 * r - h)) : 2 * r;
    EXPECT_NEAR(segment_projected_width(r, h, 0.0, -1.0), w, 1e-14);                                 // water-line chord
  }
  // half disc at angle theta from the vertical: r (1 + |cos theta|)
  for (double th : {0.3, 1.0, 2.0})
    EXPECT_NEAR(segment_projected_width(r, r, std::sin(th), std::cos(th)), r * (1 + std::fabs(std::cos(th))), 1e-14);
  // brute force: project sampled boundary points of the segment on the cross-flow line
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    const double h = 2 * r * U(gen), th = 2 * kPi * U(gen);
    const double ch = std::sin(th), cv = std::cos(th), px = -cv, py = ch;
    const double t = r - h, a = std::sqrt(h * (2 * r - h));
    // start from the two corners (chord ends), which a sampled arc only approaches to O(r dphi)
    double lo = std::min(px * a - py * t, -px * a - py * t), hi = std::max(px * a - py * t, -px * a - py * t);
    for (int i = 0; i <= 20000; ++i) {
      const double phi = 2 * kPi * i / 20000.0;
      double x = r * std::cos(phi), y = r * std::sin(phi);
      if (y > -t) { x = std::clamp(x, -a, a); y = -t; }    // replace the dry arc by the chord
      const double p = px * x + py * y;
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
    EXPECT_NEAR(segment_projected_width(r, h, ch, cv), hi - lo, 1e-6) << h << " " << th;
  }
}

TEST(Drag, ImplicitUpdateIsExactCoastDown)
{
  // fo = 0, one term: v1 = v0/(1 + c|v0|dt/m) exactly, at any dt (here 100x and 1e4x the explicit limit)
  const double m = 2.0, c = 3.0, v0 = 1.5;
  for (double factor : {0.01, 100.0, 1e4}) {
    const double dt = factor * explicit_drag_limit(m, c, v0);
    const double g = c * std::fabs(0.0 - v0);
    const double f = implicit_drag(v0, 0.0, g, g * 0.0, dt / m);
    const double v1 = v0 + dt * f / m;
    EXPECT_NEAR(v1, coast_down_velocity(v0, c / m, dt), 1e-14);
    EXPECT_GT(v1, 0.0);    // no sign change
  }
}

TEST(Drag, ImplicitUpdateHasExactTerminalVelocity)
{
  // fixed point of the scheme with a constant load is the exact terminal speed, at any dt
  const double m = 1.0, c = 0.4, weight = -9.81, u = 0.0;
  for (double dt : {1e-3, 1.0, 100.0}) {
    double v = 0.0;
    for (int n = 0; n < 20000; ++n) {
      const double g = c * std::fabs(u - v);
      v += dt / m * (weight + implicit_drag(v, weight, g, g * u, dt / m));
    }
    EXPECT_NEAR(v, -terminal_speed(-weight, c), 1e-9) << "dt=" << dt;
  }
}

TEST(DragColumn, ProjectedAreaLimits)
{
  const double A = 4.0, H = 1.0, d = 0.6;    // 2 m x 2 m, 0.6 m under
  // horizontal flow: side x depth; vertical flow: the footprint; dry: nothing
  EXPECT_DOUBLE_EQ(column_projected_area(3, A, H, d, 1.0, 0.0), 2.0 * 0.6);
  EXPECT_DOUBLE_EQ(column_projected_area(3, A, H, d, 0.0, -1.0), 4.0);
  EXPECT_EQ(column_projected_area(3, A, H, 0.0, 0.6, 0.8), 0.0);
  EXPECT_DOUBLE_EQ(column_projected_area(3, A, H, 3.0, 1.0, 0.0), 2.0 * 1.0);    // depth clamped to H
  // 2D: a w x d rectangle of unit depth: d across a horizontal flow, w across a vertical one
  EXPECT_DOUBLE_EQ(column_projected_area(2, A, H, d, 1.0, 0.0), 0.6);
  EXPECT_DOUBLE_EQ(column_projected_area(2, A, H, d, 0.0, 1.0), 4.0);
  // the direction need not be normalised
  EXPECT_DOUBLE_EQ(column_projected_area(3, A, H, d, 3.0, 4.0), (0.6 * 1.2 + 0.8 * 4.0));
}

TEST(DragColumn, ObliqueAreaIsTheBoxShadow)
{
  // an axis-aligned box [0,s]x[0,s]x[0,d] seen along e = (sin th, 0, cos th) casts a shadow of
  // |e_x| s d + |e_z| s^2 (sum of the face areas times |cos|): count raster cells of the shadow
  const double s = 1.5, d = 0.4, A = s * s, H = 2.0;
  for (double th : {0.2, 0.7, 1.2}) {
    const double ex = std::sin(th), ez = std::cos(th);
    // shadow in the plane normal to e, coordinates (q, y): q = x cos th - z sin th, y = y
    const double qlo = std::min(0.0, -d * ex), qhi = s * ez;
    const int n = 4000;
    long inside = 0;
    for (int i = 0; i < n; ++i) {
      const double q = qlo + (qhi - qlo) * (i + 0.5) / n;
      // the line x cos th - z sin th = q meets the box iff some z in [0, d] gives x in [0, s]
      const double x0 = q / ez, x1 = (q + d * ex) / ez;
      if (std::max(x0, x1) >= 0.0 && std::min(x0, x1) <= s) ++inside;
    }
    const double shadow = inside * (qhi - qlo) / n * s;    // extent in y is s everywhere
    EXPECT_NEAR(column_projected_area(3, A, H, d, ex, ez), shadow, 2e-3 * shadow) << th;
  }
}

TEST(DragColumn, LeverArm)
{
  EXPECT_DOUBLE_EQ(column_lever_arm(3, 4.0), 1.0);
  EXPECT_DOUBLE_EQ(column_lever_arm(2, 4.0), 2.0);
}

TEST(DragParticle, FormSkinAndRotationalRatesOfASubmergedSphere)
{
  // a fully submerged sphere (r = 0.5 m, 3D, z vertical) in a current u = (0.3, 0, 0), at rest
  const double r = 0.5, m = 400.0, rho = 1025.0;
  const auto w = wetted_particle<false>(3, r, m, 0.0, 0.0, -5.0, 0.0);
  EXPECT_DOUBLE_EQ(w.h, 2 * r);
  const double vi[3] = {0.0, 0.0, 0.0}, u[3] = {0.3, 0.0, 0.0};
  DragRates form;
  add_form_drag(form, w, vi, 3, 2, u, rho, 1.0, w.h);
  // gamma = 0.5 rho Cd (pi r^2) |du|, the same in every component; s = gamma u
  const double gamma = 0.5 * rho * 1.0 * kPi * r * r * 0.3;
  for (int k = 0; k < 3; k++) EXPECT_NEAR(form.g[k], gamma, 1e-9 * gamma);
  EXPECT_NEAR(form.s[0], gamma * 0.3, 1e-9 * gamma);
  EXPECT_EQ(form.s[1], 0.0);
  // skin drag: rho Ch S |du_h| on the horizontal components only, S = 4 pi r^2 submerged
  DragRates skin;
  add_skin_drag(skin, w, vi, 3, 2, u, rho, 0.003);
  EXPECT_NEAR(skin.g[0], rho * 0.003 * 4 * kPi * r * r * 0.3, 1e-9);
  EXPECT_EQ(skin.g[2], 0.0);
  // rotational drag: the implicit update of the spin against -0.5 rho Cr S r^3 |w| w, no other torque
  const double wi[3] = {0.0, 0.0, 2.0};
  double tq[3] = {0.0, 0.0, 0.0}, td[3] = {0.0, 0.0, 0.0};
  const double dt = 0.01;
  add_rotational_drag(w, rho, 0.1, m, dt, wi, tq, td);
  const double c = rotational_drag_rate(rho, 0.1, 4 * kPi * r * r, r, 2.0);
  EXPECT_NEAR(td[2], implicit_drag(2.0, 0.0, c, 0.0, dt / (kSphereInertia * m * r * r)), 1e-12);
  EXPECT_EQ(tq[2], td[2]);
  EXPECT_LT(td[2], 0.0);
}

TEST(DragParticle, ADryParticleFeelsNoWaterDrag)
{
  const auto w = wetted_particle<true>(3, 0.5, 900.0, 917.0, 1.0, 2.0, 0.0);    // column 1.5 m above the water
  EXPECT_EQ(w.h, 0.0);
  EXPECT_EQ(w.extent, 1.0);
}
