// Unit tests of the dissipated-energy terms the core laws return for compute ice/energy
// (docs/compute_ice_energy.md): plastic and slip corrections, the dashpots' shares of the
// forces, the previous overlap, and the beam's damping loads.
#include "reference.h"
#include "core/beam.h"
#include "core/block_contact.h"
#include "core/floe_contact.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace icedem;

namespace {

// A spring of stiffness k with an elastic-perfectly plastic cap f_cap, driven from 0 to
// delta_max and back in n steps: the plastic work of the cycle is the area of the loop,
// f_cap (delta_max - f_cap / k), and at every step with a positive force at both ends
// trapezoidal work = elastic energy change + plastic work, to round-off. The steps where the
// law changes branch part-way (yield, release) differ by at most k ddelta^2 / 2 each.
TEST(Dissipation, PlasticCycleIsTheLoopArea)
{
  const double k = 2e6, f_cap = 1e4, delta_max = 0.03;
  const int n = 1000;
  double delta_p = 0.0, fe_last = 0.0, delta_last = 0.0, work = 0.0, plastic = 0.0;
  for (int s = 1; s <= 2 * n; s++) {
    const double delta = s <= n ? delta_max * s / n : delta_max * (2 * n - s) / n;
    const double dp_before = delta_p;
    bool on_cap;
    const double fe = plastic_normal(k, delta, f_cap, delta_p, on_cap);
    const double w = plastic_increment_work(fe_last, fe, delta_p - dp_before);
    // the work of the elastic force over the step (trapezoid) less the change of its energy
    const double step_work = 0.5 * (fe_last + fe) * (delta - delta_last);
    const bool branch_change = (dp_before == 0.0 && delta_p > 0.0) || fe == 0.0 || fe_last == 0.0;
    if (!branch_change) {
      EXPECT_NEAR(step_work - (0.5 * fe * fe / k - 0.5 * fe_last * fe_last / k), w, 1e-9 * f_cap * delta_max) << s;
    }
    work += step_work;
    plastic += w;
    fe_last = fe;
    delta_last = delta;
  }
  // the first step leaves the elastic branch at delta_y = f_cap/k part-way: one step's triangle
  const double loop = f_cap * (delta_max - f_cap / k);
  const double kink = 0.5 * k * (delta_max / n) * (delta_max / n);
  EXPECT_NEAR(plastic, loop, 2.0 * kink);
  EXPECT_NEAR(work, plastic, 2.0 * kink);    // back at zero force: all the work was dissipated
}

// A Coulomb slider: a spring k_t dragged at constant speed against the cap mu N slides, once
// the spring holds mu N, and dissipates mu N per unit of slip; the slip is the drive less the
// spring's stretch.
TEST(Dissipation, CoulombSlipIsMuNTimesSlip)
{
  const double kt = 1e6, mu_n = 500.0, dt = 1e-3, speed = 0.2;
  const Vec3 vt{speed, 0.0, 0.0}, n{0.0, 0.0, 1.0};
  Vec3 xi;
  double slip_work = 0.0;
  const int steps = 2000;
  for (int s = 0; s < steps; s++) {
    const Vec3 xi_prev = rotate_spring(xi, n);
    xi = xi_prev + dt * vt;
    const Vec3 xi_trial = xi;
    bool sliding;
    coulomb_friction(xi, vt, kt, 0.0, 1.0, mu_n, sliding);
    if (sliding) slip_work += slip_increment_work(kt, xi_prev, xi, xi_trial);
  }
  const double slip = speed * dt * steps - xi.x;
  EXPECT_NEAR(xi.x, mu_n / kt, 1e-12);
  EXPECT_NEAR(slip_work, mu_n * slip, mu_n * speed * dt);
  EXPECT_LE(slip_work, mu_n * slip);
}

TEST(Dissipation, PreviousOverlapUndoesTheStep)
{
  const Vec3 d{0.9, 0.1, -0.05}, dv{-0.3, 0.2, 0.1};
  const double dt = 1e-3, ra = 0.5, rb = 0.45;
  EXPECT_DOUBLE_EQ(previous_overlap(ra, rb, d, dv, dt), ra + rb - norm(d - dt * dv));
  EXPECT_DOUBLE_EQ(previous_overlap(ra, rb, d, Vec3{}, dt), ra + rb - norm(d));
}

BlockCoeff block_coeff(double mu, double sigma_p, double zeta)
{
  BlockCoeff c;
  c.E = 1e7;
  c.ktr = tangential_stiffness_ratio(0.3);
  c.sqrt_ktr = std::sqrt(c.ktr);
  c.mu = mu;
  c.sigma_p = sigma_p;
  c.zeta = zeta;
  return c;
}

BlockPair block_pair(double r, double d, const Vec3 &dv)
{
  BlockPair p;
  p.n = Vec3{1.0, 0.0, 0.0};
  p.rsq = d * d;
  p.rinv = 1.0 / d;
  p.ra = p.rb = r;
  p.delta = 2.0 * r - d;
  p.dv = dv;
  p.meff = 100.0;
  return p;
}

// Elastic, not capped: the normal dashpot's share is -gamma v_n n; the tangential one -gamma_t v_t,
// with the torques -r n x f of its lever arm.
TEST(Dissipation, BlockDashpotShares)
{
  const BlockCoeff c = block_coeff(0.5, 0.0, 0.3);
  const BlockPair p = block_pair(0.5, 0.99, Vec3{-0.2, 0.05, 0.0});
  BlockHistory h;
  const BlockForces out = block_contact<true, false, false>(c, p, h, 1e-4, true);
  const double kn = block_normal_stiffness(c.E, p.ra, p.rb);
  const double gn = dashpot(c.zeta, kn, p.meff);
  EXPECT_NEAR(out.f_damp_n.x, -gn * -0.2, 1e-12 * gn);
  const double gt = gn * c.sqrt_ktr;
  EXPECT_NEAR(out.f_damp_t.y, -gt * 0.05, 1e-12 * gt);
  EXPECT_NEAR(out.tq_damp_a.z, -p.ra * out.f_damp_t.y, 1e-12 * gt);
  EXPECT_EQ(out.slip_work, 0.0);    // sticking
}

// On the cap and loading, the dashpot is cut off (f = f_cap) and its share is zero; the plastic
// work of the step is the trapezoid of the elastic force over the offset's growth.
TEST(Dissipation, BlockOnTheCap)
{
  const BlockCoeff c = block_coeff(0.0, 1e5, 0.3);
  const double dt = 1e-4;
  const BlockPair p = block_pair(0.5, 0.95, Vec3{-0.5, 0.0, 0.0});
  BlockHistory h;
  h.delta_p = 0.04;
  const BlockForces out = block_contact<false, true, false>(c, p, h, dt, true);
  ASSERT_TRUE(out.on_cap);
  EXPECT_EQ(out.f_damp_n.x, 0.0);
  const double kn = block_normal_stiffness(c.E, p.ra, p.rb);
  const double fe_prev = kn * (p.delta - dt * 0.5 - 0.04);    // the centres were dt 0.5 further apart
  EXPECT_NEAR(out.plastic_work, 0.5 * (fe_prev + out.fn) * (h.delta_p - 0.04), 1e-9 * out.fn * dt);
  // read only (the setup of a run, single()): no event
  BlockHistory h2;
  h2.delta_p = 0.04;
  EXPECT_EQ((block_contact<false, true, false>(c, p, h2, dt, false).plastic_work), 0.0);
}

// The floe contact at failure: the intact contact's elastic energy above the slip surface's cap is
// released as slip-surface work.
TEST(Dissipation, FloeFailureReleasesElasticEnergy)
{
  FloeCoeff c;
  c.E = 1e8;
  c.K_Ic = 1e4;
  c.rho_w = 1025.0;
  c.rho_i = 900.0;
  c.g = 9.81;
  FloePair p;
  p.r = 19.9;
  p.n = Vec3{1.0, 0.0, 0.0};
  p.ra = p.rb = 10.0;
  p.delta = 0.1;
  p.ha = p.hb = 1.0;
  p.meff = 1e5;
  FloeHistory h;
  const FloeForces out = floe_contact<false, false, false>(c, p, h, 1e-3, true);
  ASSERT_TRUE(out.failed);
  const double kn = floe_normal_stiffness(c.E, p.ha, p.hb);
  const double fe_prev = kn * p.delta;    // at rest: the same overlap the step before
  EXPECT_NEAR(out.slip_surface_work, 0.5 * (fe_prev + out.fn) * (fe_prev - out.fn) / kn, 1e-9 * fe_prev * p.delta);
  EXPECT_GT(out.slip_surface_work, 0.0);
}

// Without softening ('soften no') the failed contact stays plastic at F_c: failure releases only
// the overshoot of the failing step above F_c, and a further approach dd dissipates F_c dd.
TEST(Dissipation, FloeFailureWithoutSofteningIsPlasticAtTheFailureForce)
{
  FloeCoeff c;
  c.E = 1e8;
  c.K_Ic = 1e4;
  c.rho_w = 1025.0;
  c.rho_i = 900.0;
  c.g = 9.81;
  c.soften = false;
  FloePair p;
  p.r = 19.9;
  p.n = Vec3{1.0, 0.0, 0.0};
  p.ra = p.rb = 10.0;
  p.delta = 0.1;
  p.ha = p.hb = 1.0;
  p.meff = 1e5;
  FloeHistory h;
  const double dt = 1e-3, kn = floe_normal_stiffness(c.E, p.ha, p.hb);
  const double fc = floe_failure_force(c.K_Ic, p.ha, p.hb);
  const FloeForces out = floe_contact<false, false, false>(c, p, h, dt, true);
  ASSERT_TRUE(out.failed);
  EXPECT_NEAR(out.fn, fc, 1e-12 * fc);
  const double fe_prev = kn * p.delta;    // at rest: the same overlap the step before
  EXPECT_NEAR(out.slip_surface_work, 0.5 * (fe_prev + fc) * (fe_prev - fc) / kn, 1e-9 * fe_prev * p.delta);
  // the next step closes the gap by dd at the speed dd/dt: the offset grows by dd at F_c
  const double dd = 1e-3;
  p.r -= dd;
  p.delta += dd;
  p.dv = Vec3{-dd / dt, 0.0, 0.0};
  const FloeForces next = floe_contact<false, false, false>(c, p, h, dt, true);
  ASSERT_TRUE(next.failed);
  EXPECT_NEAR(next.fn, fc, 1e-9 * fc);
  EXPECT_NEAR(next.slip_surface_work, fc * dd, 1e-9 * fc * dd);
}

// The beam's damping loads are the part of beam_loads_3d that the rates drive, and their action
// dissipates: its power on the particles is minus the quadratic form of the modal dashpots.
TEST(Dissipation, BeamDampingLoads)
{
  const double L = 1.0, E = 1e9, nu = 0.3;
  const Section s = circle_section(0.5, nu);
  const BeamStiffness k = beam_stiffness(E, nu, s, L, false);
  const BeamDamping c = beam_damping(0.3, k, L, 400.0, 450.0, 40.0, 45.0, false);
  const BeamRef3 ref = beam_reference_3d(Vec3{L, 0, 0}, Quat{}, Quat{}, Vec3{0, 0, 1});
  const Quat q1 = from_rotvec(Vec3{0.01, 0.02, -0.01}), q2 = from_rotvec(Vec3{-0.02, 0.01, 0.03});
  const BeamKinematics3 kin = beam_kinematics_3d(Vec3{1.01 * L, 0.01, 0.02}, rotate(q1, ref.d1),
                                                 rotate(q2, ref.d2), rotate(q1, ref.p1), rotate(q2, ref.p2), L);
  const Vec3 v{0.3, -0.2, 0.1}, w1{0.5, 0.1, -0.3}, w2{-0.2, 0.4, 0.2};
  const BeamRates3 r = beam_rates_3d(kin, v, w1, w2);
  const BeamLoads3 all = beam_loads_3d(kin, r, k, c, L, true);
  const BeamLoads3 elastic = beam_loads_3d(kin, r, k, BeamDamping{}, L, true);
  const BeamLoads3 d = as_loads(beam_damping_loads_3d(r, c, L));
  EXPECT_NEAR(all.N, elastic.N + d.N, 1e-12 * std::fabs(all.N));
  EXPECT_NEAR(all.T, elastic.T + d.T, 1e-12 * (std::fabs(all.T) + std::fabs(d.T)));
  EXPECT_NEAR(norm(all.M1 - elastic.M1 - d.M1), 0.0, 1e-12 * norm(all.M1));
  const BeamAction3 a = beam_action_3d(kin, d);
  const double power = -dot(a.F1, v) + dot(a.tq1, w1) + dot(a.tq2, w2);
  const Vec3 ss = r.dth1 + r.dth2, aa = r.dth2 - r.dth1;
  const double form = c.c_a * r.du * r.du + c.c_t * r.dphi * r.dphi + 0.25 * c.c_s * L * L * dot(ss, ss) +
                      c.c_r * dot(aa, aa);
  EXPECT_NEAR(-power, form, 1e-9 * form);
}

}    // namespace
