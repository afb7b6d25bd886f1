// Unit tests of the beam bond laws (core/beam.h) against closed forms of beam theory.
#include "reference.h"
#include "core/beam.h"
#include "core/beam_stability.h"
#include "core/timestep.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace icedem;

namespace {

constexpr double E = 9.0e9, NU = 0.3, R = 0.5, L = 1.2;

// A bond with its reference taken at x1 = 0, x2 = (L,0,0), both orientations identity.
struct Bond3 {
  Section sec;
  BeamStiffness k;
  BeamDamping c;
  BeamRef3 ref;
  bool iso = true;

  explicit Bond3(const Section &s, bool timo = false, double zeta = 0.0) : sec(s)
  {
    k = beam_stiffness(E, NU, sec, L, timo);
    c = beam_damping(zeta, k, L, 10.0, 12.0, 0.3, 0.4, false);
    ref = beam_reference_3d(Vec3{L, 0, 0}, Quat{}, Quat{}, Vec3{0, 0, 1});
    iso = sec.I_h == sec.I_w;
  }
  BeamKinematics3 kin(const Vec3 &x, const Quat &q1, const Quat &q2) const
  {
    return beam_kinematics_3d(x, rotate(q1, ref.d1), rotate(q2, ref.d2), rotate(q1, ref.p1), rotate(q2, ref.p2),
                              ref.L0);
  }
  double energy(const Vec3 &x, const Quat &q1, const Quat &q2) const
  {
    return beam_energy_3d(kin(x, q1, q2), k, iso);
  }
  BeamAction3 action(const Vec3 &x, const Quat &q1, const Quat &q2) const
  {
    const BeamKinematics3 kk = kin(x, q1, q2);
    return beam_action_3d(kk, beam_loads_3d(kk, BeamRates3{}, k, c, ref.L0, iso));
  }
};

}    // namespace

// Section constants of the two shapes (closed forms, Roark table 10.7 for the rectangle).
TEST(BeamSection, CircleAndRectangleConstants)
{
  const Section c = circle_section(R, NU);
  EXPECT_DOUBLE_EQ(c.A, kPi * R * R);
  EXPECT_DOUBLE_EQ(c.I_h, kPi * std::pow(R, 4) / 4.0);
  EXPECT_DOUBLE_EQ(c.J, 2.0 * c.I_h);
  const Section r = rect_section(2.0, 0.5, NU);
  EXPECT_DOUBLE_EQ(r.I_h, 2.0 * 0.125 / 12.0);
  EXPECT_DOUBLE_EQ(r.I_w, 0.5 * 8.0 / 12.0);
  // square: exact J = 0.1406 a^4 (Saint-Venant); Roark's fit gives 0.1408, within 0.2 %
  EXPECT_NEAR(rect_torsion_constant(1.0, 1.0) / 0.1406, 1.0, 2e-3);
  EXPECT_NEAR(rect_torsion_constant(100.0, 1.0) / (100.0 / 3.0), 1.0, 0.01);
}

// Axial stiffness: a stretch u gives the force E A u / L along the bond.
TEST(BeamLaw, AxialStiffnessIsEAOverL)
{
  const Bond3 b(circle_section(R, NU));
  const double u = 1e-6 * L;
  const BeamAction3 a = b.action(Vec3{L + u, 0, 0}, Quat{}, Quat{});
  const double expect = E * kPi * R * R / L * u;
  EXPECT_NEAR(a.F1.x / expect, 1.0, 1e-6);    // tension pulls particle 1 towards 2: +x
  EXPECT_NEAR(a.F1.y, 0.0, 1e-9 * expect);
  EXPECT_NEAR(a.F1.z, 0.0, 1e-9 * expect);
}

// Solve the clamped-free element for the tip load P (node 1 fixed, node 2 free in z and its
// rotation about y) by Newton iteration on the core forces, and compare the tip deflection with
// P L^3 / (3 E I) (+ P L / (kappa G A) with Timoshenko). The element is exact for an end load,
// so only the geometric nonlinearity at deflection/L ~ 1e-6 remains (relative 1e-9).
static double cantilever_tip(const Bond3 &b, double P)
{
  double w = 0.0, th = 0.0;    // tip deflection (z) and rotation about y
  for (int it = 0; it < 20; it++) {
    auto residual = [&](double ww, double tt, double &rz, double &ry) {
      const BeamAction3 a = b.action(Vec3{L, 0, ww}, Quat{}, from_rotvec(Vec3{0, tt, 0}));
      rz = -a.F1.z + P;    // force on node 2 is -F1, plus the load P along +z
      ry = a.tq2.y;
    };
    double r1, r2;
    residual(w, th, r1, r2);
    const double hw = 1e-9 * L, ht = 1e-9;
    double a11, a21, a12, a22;
    residual(w + hw, th, a11, a21);
    residual(w, th + ht, a12, a22);
    a11 = (a11 - r1) / hw, a21 = (a21 - r2) / hw, a12 = (a12 - r1) / ht, a22 = (a22 - r2) / ht;
    const double det = a11 * a22 - a12 * a21;
    w -= (a22 * r1 - a12 * r2) / det;
    th -= (-a21 * r1 + a11 * r2) / det;
  }
  return w;
}

TEST(BeamLaw, CantileverEulerBernoulli)
{
  const Bond3 b(circle_section(R, NU));
  const double I = kPi * std::pow(R, 4) / 4.0;
  const double P = 1e-6 * 3.0 * E * I / (L * L);    // deflection 1e-6 L
  EXPECT_NEAR(cantilever_tip(b, P) / (P * L * L * L / (3.0 * E * I)), 1.0, 1e-6);
}

TEST(BeamLaw, CantileverTimoshenkoAddsShearDeflection)
{
  const Section s = circle_section(R, NU);
  const Bond3 b(s, true);
  const double G = shear_modulus(E, NU);
  const double P = 1e-6 * 3.0 * E * s.I_h / (L * L);
  const double expect = cantilever_deflection(P, L, E, s.I_h, G, s.kappa, s.A, true);
  EXPECT_NEAR(expect, P * L * L * L / (3.0 * E * s.I_h) + P * L / (s.kappa * G * s.A), 1e-18);
  EXPECT_NEAR(cantilever_tip(b, P) / expect, 1.0, 1e-6);
  // the shear term is not negligible for this stubby element (L/R = 2.4): > 10 %
  EXPECT_GT(expect / (P * L * L * L / (3.0 * E * s.I_h)), 1.1);
}

// Rectangle: deflection along the height axis (z) uses I_h = W H^3 / 12.
TEST(BeamLaw, CantileverRectangleBendsAboutTheWeakAxis)
{
  const Section s = rect_section(1.0, 0.25, NU);
  const Bond3 b(s);
  const double P = 1e-6 * 3.0 * E * s.I_h / (L * L);
  EXPECT_NEAR(cantilever_tip(b, P) / (P * L * L * L / (3.0 * E * s.I_h)), 1.0, 1e-6);
}

// Torsion: a twist phi of node 2 about the bond axis gives the torque G J phi / L.
TEST(BeamLaw, TorsionIsGJOverL)
{
  const Section s = circle_section(R, NU);
  const Bond3 b(s);
  const double phi = 1e-6;
  const BeamAction3 a = b.action(Vec3{L, 0, 0}, Quat{}, from_rotvec(Vec3{phi, 0, 0}));
  const double T = shear_modulus(E, NU) * s.J / L * phi;
  EXPECT_NEAR(-a.tq2.x / T, 1.0, 1e-9);
  EXPECT_NEAR(a.tq1.x / T, 1.0, 1e-9);
  EXPECT_NEAR(torsion_angle(T, L, shear_modulus(E, NU), s.J), phi, 1e-18);
}

// Forces and torques are the exact gradient of the energy (conservative bond), for a finite,
// general deformation, circle and rectangle: central differences agree to 1e-6 relative.
TEST(BeamLaw, ForcesAreTheEnergyGradient)
{
  for (int shape = 0; shape < 2; shape++) {
    const Bond3 b(shape == 0 ? circle_section(R, NU) : rect_section(0.8, 0.3, NU), true);
    const Vec3 x{L * 1.01, 0.05, -0.03};
    const Quat q1 = from_rotvec(Vec3{0.03, -0.02, 0.04});
    const Quat q2 = from_rotvec(Vec3{-0.05, 0.06, 0.02});
    const BeamAction3 a = b.action(x, q1, q2);
    const double h = 1e-7;
    const Vec3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
    const Vec3 dirs[3] = {ex, ey, ez};
    const double F1[3] = {a.F1.x, a.F1.y, a.F1.z};
    const double T1[3] = {a.tq1.x, a.tq1.y, a.tq1.z};
    const double T2[3] = {a.tq2.x, a.tq2.y, a.tq2.z};
    double scale_f = norm(a.F1), scale_t = norm(a.tq1) + norm(a.tq2);
    for (int d = 0; d < 3; d++) {
      // x = x2 - x1: dU/dx = F1 (F2 = -F1 = -dU/dx2)
      const double dU = (b.energy(x + h * dirs[d], q1, q2) - b.energy(x - h * dirs[d], q1, q2)) / (2 * h);
      EXPECT_NEAR(dU, F1[d], 1e-6 * scale_f) << "shape " << shape << " force " << d;
      // space-frame rotation of particle 1 or 2: dU/dw_i = -tq_i
      const double dU1 = (b.energy(x, from_rotvec(h * dirs[d]) * q1, q2) -
                          b.energy(x, from_rotvec(-h * dirs[d]) * q1, q2)) / (2 * h);
      const double dU2 = (b.energy(x, q1, from_rotvec(h * dirs[d]) * q2) -
                          b.energy(x, q1, from_rotvec(-h * dirs[d]) * q2)) / (2 * h);
      EXPECT_NEAR(-dU1, T1[d], 1e-6 * scale_t) << "shape " << shape << " torque1 " << d;
      EXPECT_NEAR(-dU2, T2[d], 1e-6 * scale_t) << "shape " << shape << " torque2 " << d;
    }
  }
}

// Rigid motions cost nothing: a rotated and translated bond has zero energy and force.
TEST(BeamLaw, RigidRotationIsFree)
{
  const Bond3 b(rect_section(0.8, 0.3, NU));
  const Quat q = from_rotvec(Vec3{0.7, -0.4, 1.1});
  const Vec3 x = rotate(q, Vec3{L, 0, 0});
  EXPECT_NEAR(b.energy(x, q, q), 0.0, 1e-12 * E);
  const BeamAction3 a = b.action(x, q, q);
  EXPECT_NEAR(norm(a.F1) + norm(a.tq1) + norm(a.tq2), 0.0, 1e-6);
}

// Damping only removes energy: the power of the damping loads on the rates is <= 0.
TEST(BeamLaw, DampingDissipates)
{
  const Section s = circle_section(R, NU);
  const BeamStiffness k = beam_stiffness(E, NU, s, L, false);
  const BeamDamping c = beam_damping(0.7, k, L, 10.0, 12.0, 0.3, 0.4, false);
  const BeamStiffness zero{};
  const BeamRef3 ref = beam_reference_3d(Vec3{L, 0, 0}, Quat{}, Quat{}, Vec3{0, 0, 1});
  const Quat q1 = from_rotvec(Vec3{0.01, 0.02, -0.01}), q2 = from_rotvec(Vec3{-0.02, 0.01, 0.03});
  const BeamKinematics3 kin = beam_kinematics_3d(Vec3{L, 0.01, 0.02}, rotate(q1, ref.d1), rotate(q2, ref.d2),
                                                 rotate(q1, ref.p1), rotate(q2, ref.p2), L);
  for (int t = 0; t < 20; t++) {
    const Vec3 v{std::sin(1.0 + t), std::cos(2.0 * t), std::sin(0.3 * t * t)};
    const Vec3 w1{std::cos(0.7 * t), std::sin(t + 0.5), -0.3}, w2{0.2 * t - 2, std::sin(3.0 * t), 1.0};
    const BeamRates3 r = beam_rates_3d(kin, v, w1, w2);
    const BeamLoads3 l = beam_loads_3d(kin, r, zero, c, L, true);
    const BeamAction3 a = beam_action_3d(kin, l);
    // power of the forces and torques on the particles: F2.v2 + F1.v1 = -F1.v, plus torques
    const double power = -dot(a.F1, v) + dot(a.tq1, w1) + dot(a.tq2, w2);
    EXPECT_LE(power, 1e-12 * (std::fabs(dot(a.F1, v)) + 1.0)) << t;
  }
}

// 2D path: the same cantilever closed form through the in-plane kinematics.
TEST(BeamLaw, Cantilever2D)
{
  const Section s = circle_section(R, NU);
  for (int timo = 0; timo < 2; timo++) {
    const BeamStiffness k = beam_stiffness(E, NU, s, L, timo == 1);
    const BeamDamping c{};
    const double G = shear_modulus(E, NU);
    const double P = 1e-6 * 3.0 * E * s.I_h / (L * L);
    double w = 0.0, th = 0.0;
    auto residual = [&](double ww, double tt, double &ry, double &rt) {
      const double q2[4] = {std::cos(0.5 * tt), 0, 0, std::sin(0.5 * tt)};
      double a2x, a2y;
      rotate_2d(q2, 1.0, 0.0, a2x, a2y);
      const BeamKinematics2 kin = beam_kinematics_2d(L, ww, 1.0, 0.0, a2x, a2y, L);
      const BeamLoads2 l = beam_loads_2d(kin, 0, 0, 0, 0, k, c, L);
      double f1x, f1y;
      beam_action_2d(kin, l, f1x, f1y);
      ry = -f1y + P;
      rt = -l.M2;
    };
    for (int it = 0; it < 20; it++) {
      double r1, r2, a11, a21, a12, a22;
      residual(w, th, r1, r2);
      const double hw = 1e-9 * L, ht = 1e-9;
      residual(w + hw, th, a11, a21);
      residual(w, th + ht, a12, a22);
      a11 = (a11 - r1) / hw, a21 = (a21 - r2) / hw, a12 = (a12 - r1) / ht, a22 = (a22 - r2) / ht;
      const double det = a11 * a22 - a12 * a21;
      w -= (a22 * r1 - a12 * r2) / det;
      th -= (-a21 * r1 + a11 * r2) / det;
    }
    const double expect = cantilever_deflection(P, L, E, s.I_h, G, s.kappa, s.A, timo == 1);
    EXPECT_NEAR(w / expect, 1.0, 1e-6) << "timoshenko " << timo;
  }
}

// Failure at exactly the strength in each pure mode; never in pure compression. The loads are
// end moments on a bond along x whose section height axis b1 is z: M along y bends the height
// plane (M_h), M along z the width plane (M_w).
TEST(BeamFailure, ExactlyAtStrengthInEachPureMode)
{
  const double st = 1.0e6, ts = 0.5e6, invL = 1.0 / L;
  const Vec3 b1{0.0, 0.0, 1.0};
  for (int shape = 0; shape < 2; shape++) {
    const Section s = shape == 0 ? circle_section(R, NU) : rect_section(0.8, 0.3, NU);
    const StressFactors f = stress_factors(s);
    const bool iso = shape == 0;
    auto ratio = [&](double N, Vec3 M1, Vec3 M2, double T) {
      BeamLoads3 l;
      l.N = N;
      l.M1 = M1;
      l.M2 = M2;
      l.T = T;
      return failure_ratio(beam_stress_3d(l, b1, invL, f, iso), 1.0 / st, 1.0 / ts);
    };
    // pure tension N = sigma_t A
    EXPECT_NEAR(ratio(st * s.A, Vec3{}, Vec3{}, 0.0), 1.0, 1e-14);
    // pure bending (equal and opposite end moments, so V = 0) about each axis: M = sigma_t I / c
    const double mh = st * s.I_h / s.c_h, mw = st * s.I_w / s.c_w;
    EXPECT_NEAR(ratio(0.0, Vec3{0, mh, 0}, Vec3{0, -mh, 0}, 0.0), 1.0, 1e-14);
    if (!iso) {
      EXPECT_NEAR(ratio(0.0, Vec3{0, 0, mw}, Vec3{0, 0, -mw}, 0.0), 1.0, 1e-14);
    }
    // transverse shear V = |M1 + M2|/L = tau_s A / alpha (moments small enough not to bend it
    // to failure), pure torsion T = tau_s J / c_t
    const double V = ts * s.A / s.alpha_s;
    EXPECT_NEAR(ratio(0.0, Vec3{0, 0.5 * V * L, 0}, Vec3{0, 0.5 * V * L, 0}, 0.0),
                std::max(1.0, 0.5 * V * L * f.h / st), 1e-12);
    EXPECT_NEAR(ratio(0.0, Vec3{}, Vec3{}, ts * s.J / s.c_t), 1.0, 1e-14);
    // just below: no failure, and the break test agrees
    EXPECT_FALSE(beam_breaks(ratio(0.999999 * st * s.A, Vec3{}, Vec3{}, 0.0)));
    EXPECT_TRUE(beam_breaks(ratio(st * s.A, Vec3{}, Vec3{}, 0.0)));
    // pure compression of any size never fails
    for (double N : {-1.0, -st * s.A, -1e6 * st * s.A})
      EXPECT_FALSE(beam_breaks(ratio(N, Vec3{}, Vec3{}, 0.0)));
  }
  // a circle bends alike in every direction: sigma = |M| R / I
  const Section c = circle_section(R, NU);
  BeamLoads3 l;
  l.M1 = Vec3{0.0, 3.0, 4.0};
  l.M2 = -1.0 * l.M1;
  EXPECT_NEAR(beam_stress_3d(l, b1, invL, stress_factors(c), true).sigma, 5.0 * R / c.I_h, 1e-9);
}

// 2D: in-plane bending and shear, no torsion
TEST(BeamFailure, TwoDimensionalStress)
{
  const Section s = rect_section(1.0, 0.5, NU);
  BeamLoads2 l;
  l.N = 10.0;
  l.M1 = 2.0;
  l.M2 = -3.0;
  const BeamStress st = beam_stress_2d(l, 1.0 / L, stress_factors(s));
  EXPECT_NEAR(st.sigma, 10.0 / s.A + 3.0 * s.c_h / s.I_h, 1e-9);
  EXPECT_NEAR(st.tau, s.alpha_s * (1.0 / L) / s.A, 1e-12);
  EXPECT_DOUBLE_EQ(st.Mmax, 3.0);
}

// Pure compression through the full bond law: the fibre stress is negative.
TEST(BeamFailure, CompressedBondHasNoTensileFibre)
{
  const Bond3 b(circle_section(R, NU));
  const BeamKinematics3 kin = b.kin(Vec3{0.9 * L, 0, 0}, Quat{}, Quat{});
  const BeamLoads3 l = beam_loads_3d(kin, BeamRates3{}, b.k, b.c, L, true);
  EXPECT_LT(l.N, 0.0);
  EXPECT_LT(beam_stress_3d(l, kin.b1, kin.invL, stress_factors(b.sec), true).sigma, 0.0);
}

// Stability: two masses on a spring, omega^2 = k (1/m1 + 1/m2); the damped limit follows
// (2/omega)(sqrt(1+zeta^2) - zeta).
TEST(BeamStability, AxialModeAndDampedLimit)
{
  BeamStiffness k;
  k.k_a = 100.0;
  EXPECT_DOUBLE_EQ(bond_omega2(k, 1.0, 2.0, 3.0, 1.0, 1.0, true), 100.0 * (0.5 + 1.0 / 3.0));
  EXPECT_DOUBLE_EQ(critical_step(4.0, 0.0), 1.0);
  const double w = 3.0, z = 0.4;
  EXPECT_NEAR(critical_step(w * w, 2 * z * w), (2.0 / w) * (std::sqrt(1 + z * z) - z), 1e-14);
  // bending block of a stiff element has two positive eigenvalues: the largest exceeds the
  // single-rotation estimate kd / I
  const double lam = bending_block_omega2(4.0, 2.0, 1.0, 1.0, 1.0, 0.1, 0.1);
  EXPECT_GT(lam, 4.0 / 0.1);
}

// In 2D only the h-plane bends (beam_loads_2d), so its damping must follow the h-plane stiffness
// even when the out-of-plane (w-plane) one is larger: a unit-depth section 1 x 0.2 has
// I_w/I_h = 25, and taking the stiffer plane would over-damp the in-plane modes by 5x.
TEST(BeamLaw, TwoDimensionalDampingFollowsTheInPlaneBending)
{
  const Section s = rect_section(1.0, 0.2, NU);
  const BeamStiffness k = beam_stiffness(E, NU, s, L, false);
  ASSERT_GT(k.kd_w, k.kd_h);
  const double m1 = 10.0, m2 = 12.0, I1 = 0.3, I2 = 0.4, zeta = 0.5;
  const BeamDamping c2 = beam_damping(zeta, k, L, m1, m2, I1, I2, true);
  EXPECT_NEAR(c2.c_r, 2.0 * zeta * std::sqrt(0.5 * (k.kd_h - k.ko_h) * reduced(I1, I2)), 1e-12 * c2.c_r);
  EXPECT_NEAR(c2.c_s, 2.0 * zeta * std::sqrt(2.0 * (k.kd_h + k.ko_h) / (L * L) * reduced(m1, m2)), 1e-12 * c2.c_s);
  const BeamDamping c3 = beam_damping(zeta, k, L, m1, m2, I1, I2, false);
  EXPECT_NEAR(c3.c_r / c2.c_r, 5.0, 1e-9);    // sqrt(I_w/I_h)
}
