// Core buoyancy laws (src_ice/core/buoyancy.h) against closed forms and independent quadrature.
#include "reference.h"
#include "core/buoyancy.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace icedem;

namespace {
// Simpson quadrature of f over [a, b] with n (even) intervals: an independent check of the closed forms.
template <class F> double simpson(F f, double a, double b, int n = 2000)
{
  const double dx = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * dx);
  return s * dx / 3.0;
}
constexpr double kTight = 1e-12;    // closed forms: round-off only
}    // namespace

TEST(Buoyancy, DepthIsClampedToTheParticle)
{
  EXPECT_DOUBLE_EQ(submerged_depth(0.5, 2.0, 0.0), 0.0);      // fully dry
  EXPECT_DOUBLE_EQ(submerged_depth(0.5, -2.0, 0.0), 1.0);     // fully submerged: 2r
  EXPECT_DOUBLE_EQ(submerged_depth(0.5, 0.0, 0.0), 0.5);      // centre at the surface: r
  EXPECT_DOUBLE_EQ(submerged_depth(0.5, 0.25, 0.0), 0.25);
}

TEST(Buoyancy, CapVolumeEdgeCases)
{
  const double r = 0.7;
  EXPECT_EQ(cap_volume(r, 0.0), 0.0);
  EXPECT_NEAR(cap_volume(r, r), 2.0 / 3.0 * kPi * r * r * r, kTight);             // exactly half
  EXPECT_NEAR(cap_volume(r, 2 * r), 4.0 / 3.0 * kPi * r * r * r, kTight);         // fully submerged
  EXPECT_NEAR(cap_volume(r, 5 * r), 4.0 / 3.0 * kPi * r * r * r, kTight);         // clamped
  EXPECT_EQ(cap_volume(r, -1.0), 0.0);
}

TEST(Buoyancy, CapVolumeMatchesSlicedDiscs)
{
  // V(h) = int_0^h pi (2 r z - z^2) dz, slices of the sphere from its bottom
  const double r = 1.3;
  for (double h : {0.01, 0.3, 1.0, 1.3, 2.0, 2.59}) {
    const double q = simpson([r](double z) { return kPi * (2 * r * z - z * z); }, 0.0, h);
    EXPECT_NEAR(cap_volume(r, h), q, 1e-10 * cap_volume(r, 2 * r)) << "h=" << h;
  }
}

TEST(Buoyancy, SegmentAreaEdgeCases)
{
  const double r = 0.4;
  EXPECT_EQ(segment_area(r, 0.0), 0.0);
  EXPECT_NEAR(segment_area(r, r), 0.5 * kPi * r * r, kTight);
  EXPECT_NEAR(segment_area(r, 2 * r), kPi * r * r, kTight);
  EXPECT_NEAR(segment_area(r, 3 * r), kPi * r * r, kTight);
  // symmetry: A(h) + A(2r - h) = pi r^2
  for (double h : {0.01, 0.1, 0.33, 0.6})
    EXPECT_NEAR(segment_area(r, h) + segment_area(r, 2 * r - h), kPi * r * r, kTight);
}

TEST(Buoyancy, SegmentAreaMatchesSlicedChords)
{
  // A(h) = int_0^h 2 sqrt(2 r y - y^2) dy; substitute y = r(1 - cos a) for a smooth integrand
  const double r = 0.9;
  for (double h : {1e-3, 0.2, 0.9, 1.5, 1.8}) {
    const double amax = std::acos((r - h) / r);
    const double q = simpson([r](double a) { return 2.0 * r * r * std::sin(a) * std::sin(a); }, 0.0, amax);
    EXPECT_NEAR(segment_area(r, h), q, 1e-11) << "h=" << h;
  }
  // small-depth asymptote A ~ (4 sqrt 2 / 3) sqrt(r) h^(3/2), relative error O(h/r)
  const double h = 1e-6;
  EXPECT_NEAR(segment_area(r, h) / (4.0 * std::sqrt(2.0) / 3.0 * std::sqrt(r) * std::pow(h, 1.5)), 1.0, 1e-5);
}

TEST(Buoyancy, PotentialIsTheIntegralOfTheSubmergedMeasure)
{
  // dU/dd = Vsub: central differences of the potential against the measure, both dimensions
  for (int dim : {2, 3}) {
    const double r = 0.8;
    for (double d : {0.05, 0.4, 0.8, 1.2, 1.55, 2.5}) {
      const double e = 1e-6;
      const double deriv = (buoyancy_potential(dim, r, d + e) - buoyancy_potential(dim, r, d - e)) / (2 * e);
      const double want = submerged_measure(dim, r, std::min(d, 2 * r));
      EXPECT_NEAR(deriv, want, 1e-7 * full_measure(dim, r)) << "dim=" << dim << " d=" << d;
    }
    EXPECT_EQ(buoyancy_potential(dim, r, -0.1), 0.0);
  }
  // totals at full submersion: W(2r) = (4/3) pi r^4 (sphere), pi r^3 (disc)
  EXPECT_NEAR(cap_volume_integral(0.8, 1.6), 4.0 / 3.0 * kPi * std::pow(0.8, 4), kTight);
  EXPECT_NEAR(segment_area_integral(0.8, 1.6), kPi * std::pow(0.8, 3), kTight);
  EXPECT_NEAR(segment_area_integral(0.8, 0.0), 0.0, kTight);
}

TEST(Buoyancy, WettedSurfaces)
{
  const double r = 0.5;
  EXPECT_NEAR(cap_wetted_area(r, 2 * r), 4 * kPi * r * r, kTight);
  EXPECT_NEAR(cap_wetted_area(r, r), 2 * kPi * r * r, kTight);
  EXPECT_NEAR(segment_wetted_length(r, r), kPi * r, kTight);
  EXPECT_NEAR(segment_wetted_length(r, 2 * r), 2 * kPi * r, kTight);
  EXPECT_EQ(segment_wetted_length(r, 0.0), 0.0);
}

TEST(Buoyancy, FloatingDraft)
{
  // a neutrally half-dense body floats centre-on-surface; draft balances weight exactly
  EXPECT_NEAR(floating_draft(3, 1.0, 0.5), 1.0, 1e-12);
  EXPECT_NEAR(floating_draft(2, 1.0, 0.5), 1.0, 1e-12);
  const double r = 0.6, ratio = 917.0 / 1025.0;
  for (int dim : {2, 3}) {
    const double h = floating_draft(dim, r, ratio);
    EXPECT_NEAR(submerged_measure(dim, r, h), ratio * full_measure(dim, r), 1e-13);
    EXPECT_GT(h, r);    // denser than half: more than half submerged
  }
}

// ---- column particles (vertical prism of height H, footprint A = m / (rho_i H)) ----

TEST(BuoyancyColumn, FootprintCarriesTheMass)
{
  // a 2 m x 2 m x 0.5 m slab of ice: m = rho_i A H, so A comes back as 4 m^2 (3D) / w = 4 m (2D)
  const double rho_i = 917.0, H = 0.5, A = 4.0;
  EXPECT_NEAR(column_footprint(rho_i * A * H, rho_i, H), A, 1e-15);
}

TEST(BuoyancyColumn, DepthAndVolumeEdgeCases)
{
  const double H = 0.8, A = 2.5;
  // dry: bottom (centre - H/2) at or above the surface
  EXPECT_EQ(column_submerged_depth(H, 0.4, 0.0), 0.0);
  EXPECT_EQ(column_submerged_depth(H, 3.0, 0.0), 0.0);
  EXPECT_EQ(column_submerged_measure(A, H, column_submerged_depth(H, 3.0, 0.0)), 0.0);
  // exactly half: centre on the surface
  EXPECT_DOUBLE_EQ(column_submerged_depth(H, 1.0, 1.0), 0.5 * H);
  EXPECT_DOUBLE_EQ(column_submerged_measure(A, H, 0.5 * H), 0.5 * A * H);
  // fully submerged, and clamped beyond
  EXPECT_DOUBLE_EQ(column_submerged_depth(H, -0.4, 0.0), H);
  EXPECT_DOUBLE_EQ(column_submerged_depth(H, -7.0, 0.0), H);
  EXPECT_DOUBLE_EQ(column_submerged_measure(A, H, 5.0 * H), A * H);
  EXPECT_EQ(column_submerged_measure(A, H, -1.0), 0.0);
  // in between: linear in the immersion
  EXPECT_DOUBLE_EQ(column_submerged_measure(A, H, column_submerged_depth(H, 0.3, 0.0)), A * 0.1);
}

TEST(BuoyancyColumn, PotentialIsTheIntegralOfTheVolume)
{
  // F = rho_w g V(e) = -dU/dz with e = level - z + H/2: dW/de = V(e) (central differences, smooth away
  // from the kinks at e = 0 and e = H), W continuous at the kinks, and W = Simpson's integral of V
  const double H = 0.6, A = 1.7, step = 1e-6;
  for (double e : {0.05, 0.3, 0.59, 0.61, 1.5}) {
    const double dw = (column_buoyancy_potential(A, H, e + step) - column_buoyancy_potential(A, H, e - step)) / (2 * step);
    EXPECT_NEAR(dw, column_submerged_measure(A, H, e), 1e-8) << e;
    const double w = simpson([&](double s) { return column_submerged_measure(A, H, s); }, 0.0, e, 20000);
    EXPECT_NEAR(column_buoyancy_potential(A, H, e), w, 1e-6 * A * H * H) << e;
  }
  EXPECT_EQ(column_buoyancy_potential(A, H, 0.0), 0.0);
  EXPECT_EQ(column_buoyancy_potential(A, H, -1.0), 0.0);
  EXPECT_NEAR(column_buoyancy_potential(A, H, H), 0.5 * A * H * H, kTight);
  EXPECT_NEAR(column_buoyancy_potential(A, H, H * (1 + 1e-12)), 0.5 * A * H * H, 1e-10);
}

TEST(BuoyancyColumn, DraftBalancesTheWeight)
{
  // rho_w A d g = m g with m = rho_i A H: d = H rho_i/rho_w, exactly; clamped for a body denser than water
  const double rho_i = 917.0, rho_w = 1025.0, H = 1.2, A = 3.0;
  const double d = column_draft(H, rho_i / rho_w);
  EXPECT_NEAR(rho_w * column_submerged_measure(A, H, d), rho_i * A * H, 1e-9);
  EXPECT_NEAR(d, H * 917.0 / 1025.0, 1e-15);
  EXPECT_EQ(column_draft(H, 1.5), H);
  EXPECT_EQ(column_draft(H, 0.5), 0.5 * H);
}

TEST(BuoyancyColumn, WettedSurface)
{
  const double A = 4.0, H = 1.0;    // 2 m x 2 m footprint
  EXPECT_EQ(column_wetted_surface(3, A, H, 0.0), 0.0);                  // dry
  EXPECT_DOUBLE_EQ(column_wetted_surface(3, A, H, 0.5), 4.0 + 4 * 2 * 0.5);    // bottom + four sides
  EXPECT_DOUBLE_EQ(column_wetted_surface(3, A, H, 9.0), 4.0 + 4 * 2 * 1.0);    // clamped to H
  EXPECT_DOUBLE_EQ(column_wetted_surface(2, A, H, 0.5), 4.0 + 2 * 0.5);        // 2D: bottom width + two sides
}

TEST(Floatation, SphereHalfSubmergedAndDry)
{
  // centre on the water line: half the sphere (3D) or disc (2D) is under water; above it by more than r: dry
  const double r = 0.7;
  const Floatation half3 = sphere_floatation(3, r, 2.0, 2.0);
  EXPECT_TRUE(half3.wet);
  EXPECT_NEAR(half3.submerged, 0.5 * 4.0 / 3.0 * M_PI * r * r * r, kTight);
  EXPECT_NEAR(half3.full, 4.0 / 3.0 * M_PI * r * r * r, kTight);
  // potential: W(r) = pi (r^4/3 - r^4/12) = pi r^4 / 4 of the cap integral
  EXPECT_NEAR(half3.potential, M_PI * std::pow(r, 4) / 4.0, kTight);
  const Floatation half2 = sphere_floatation(2, r, 0.0, 0.0);
  EXPECT_NEAR(half2.submerged, 0.5 * M_PI * r * r, kTight);
  const Floatation dry = sphere_floatation(3, r, 2.0 + r + 1e-9, 2.0);
  EXPECT_FALSE(dry.wet);
  EXPECT_EQ(dry.submerged, 0.0);
  // deep under: the whole measure, and a potential that keeps rising linearly with depth (F = -dU/dz)
  const Floatation deep = sphere_floatation(3, r, -10.0, 0.0), deeper = sphere_floatation(3, r, -11.0, 0.0);
  EXPECT_NEAR(deep.submerged, deep.full, kTight);
  EXPECT_NEAR(deeper.potential - deep.potential, deep.full, 1e-9);
}

TEST(Floatation, ColumnAtItsDraftCarriesItsWeight)
{
  // a column at its floating draft d = H rho_i / rho_w: rho_w V_sub = m, the footprint from the mass
  const double rho_i = 917.0, rho_w = 1025.0, H = 1.2, m = 2500.0;
  const double d = H * rho_i / rho_w;
  const Floatation w = column_floatation(m, rho_i, H, 0.5 * H - d, 0.0);
  EXPECT_TRUE(w.wet);
  EXPECT_NEAR(rho_w * w.submerged, m, 1e-9);
  EXPECT_NEAR(w.full, m / rho_i, 1e-12);
  EXPECT_NEAR(w.potential, 0.5 * (m / (rho_i * H)) * d * d, 1e-12);
  EXPECT_FALSE(column_floatation(m, rho_i, H, 0.5 * H + 1e-9, 0.0).wet);
}
