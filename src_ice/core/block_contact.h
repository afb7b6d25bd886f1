// IceDEM core: the whole ice-block contact law of pair_style ice/contact, composed from the
// laws of core/contact.h, engine-free. compute() and single() of the pair style both call it.
// Everything is seen from particle a (the lower atom ID): n points from b to a, forces act on a.
#ifndef ICEDEM_CORE_BLOCK_CONTACT_H
#define ICEDEM_CORE_BLOCK_CONTACT_H

#include "core/contact.h"

#include <limits>

namespace icedem {

// per type pair: E, k_t/k_n and its square root, Coulomb mu, plastic limit sigma_p (0: none),
// damping ratio, the rolling-resistance coefficient, and the intact core: the overlap, as a
// fraction of the smaller diameter, beyond which the blocks' uncrushed cores carry the load
// elastically (0: none)
struct BlockCoeff {
  double E = 0.0, ktr = 0.0, sqrt_ktr = 0.0, mu = 0.0, sigma_p = 0.0, zeta = 0.0, mu_roll = 0.0;
  double core = 0.0;
};

// one touching pair: unit normal n (b to a), |d|^2 and 1/|d|, radii, overlap, the depth of a 2D
// contact (0 in 3D), relative velocity v_a - v_b, angular velocities, reduced mass
struct BlockPair {
  Vec3 n;
  double rsq = 0.0, rinv = 0.0, ra = 0.0, rb = 0.0, delta = 0.0, depth_2d = 0.0;
  Vec3 dv, wa, wb;
  double meff = 0.0;
};

// the contact's history: tangential spring xi and plastic offset delta_p
struct BlockHistory {
  Vec3 xi;
  double delta_p = 0.0;
  bool sliding = false;    // the contact slid at its last step (its spring alone carried f_t)
};

struct BlockForces {
  Vec3 f, torque_a, torque_b;    // force on a (-f on b), torques on a and on b
  double fn = 0.0;               // normal force, > 0 repulsive
  double energy = 0.0;           // elastic energy: normal 0.5 f_e^2/k_n plus tangential spring
  bool on_cap = false, sliding = false;
  bool on_core = false;          // the intact core carries the normal load
  // the dissipative parts (docs/compute_ice_energy.md): the force on a of the normal dashpot
  // (the total normal force less its elastic part) and of the tangential dashpot, the torques on
  // a and b of the tangential dashpot and the rolling resistance; with advance, the energy this
  // step's plastic and Coulomb corrections removed, and the tangential spring's energy before
  // the step (the spring's energy after it is in energy)
  Vec3 f_damp_n, f_damp_t, tq_damp_a, tq_damp_b;
  double plastic_work = 0.0, slip_work = 0.0, spring_before = 0.0, spring_after = 0.0;
};

// delta_c = core d_min, d_min = 2 min(r_a, r_b): the overlap where the intact core takes over
inline double block_core_overlap(const BlockCoeff &c, const BlockPair &p)
{
  return c.core * 2.0 * std::min(p.ra, p.rb);
}

// f_cap = sigma_p A: the plastic limit's force, A the lens disc (3D) or chord x depth (2D)
inline double block_force_cap(const BlockCoeff &c, const BlockPair &p)
{
  if (!(c.sigma_p > 0.0)) return std::numeric_limits<double>::infinity();
  const double a_sq = contact_radius_sq_inv(p.ra, p.rb, p.rsq, p.rinv);
  const double area = p.depth_2d > 0.0 ? contact_area_2d(a_sq, p.depth_2d) : contact_area_3d(a_sq);
  return c.sigma_p * area;
}

// The block contact: linear spring-dashpot normal force k_n = E R* capped by sigma_p A with a
// plastic offset (Hopkins), Coulomb friction on a Cundall-Strack spring (k_t from Mindlin), and
// constant rolling torque (Zhou et al. 1999). With CORE, crushing stops at the intact core: beyond
// the overlap delta_c = core d_min the normal force is at least the elastic k_n (delta - delta_c)
// (plus the dashpot), so blocks cannot slide through each other at the cap's constant force
// (the crushed volume is bounded, as in crushing models with a finite crushable zone). With
// advance, the history moves on by one step dt (the spring turns with the contact and grows by
// dt v_t, the offset follows the cap); without, it is only read (the setup of a run, single()).
// Features off at compile time cost nothing.
template <bool FRICTION, bool PLASTIC, bool ROLLING, bool CORE = false>
inline BlockForces block_contact(const BlockCoeff &c, const BlockPair &p, BlockHistory &h, double dt,
                                 bool advance)
{
  BlockForces out;
  const double vn = dot(p.dv, p.n);
  const double kn = block_normal_stiffness(c.E, p.ra, p.rb);
  const double gn = dashpot(c.zeta, kn, p.meff);
  const double fdamp = -gn * vn;
  double energy_n, f_elastic;
  if (PLASTIC) {
    const double fcap = block_force_cap(c, p);
    double delta_p = h.delta_p;
    const double fe = plastic_normal(kn, p.delta, fcap, delta_p, out.on_cap);
    out.fn = capped_normal(fe, fdamp, fcap);
    energy_n = 0.5 * fe * fe / kn;
    f_elastic = fe;
    if (CORE) {
      const double excess = p.delta - block_core_overlap(c, p);
      if (excess > 0.0 && kn * excess > fe) {
        out.fn = std::max(out.fn, kn * excess + fdamp);
        energy_n = 0.5 * kn * excess * excess;
        f_elastic = kn * excess;
        out.on_core = true;
      }
    }
    // the cap's crushing dissipates; while the intact core carries the load the contact is elastic
    if (advance && !out.on_core && delta_p > h.delta_p) {
      const double delta_prev = previous_overlap(p.ra, p.rb, (1.0 / p.rinv) * p.n, p.dv, dt);
      const double fe_prev = std::max(0.0, kn * (delta_prev - h.delta_p));
      out.plastic_work = plastic_increment_work(fe_prev, fe, delta_p - h.delta_p);
    }
    if (advance) h.delta_p = delta_p;
  } else {
    out.fn = kn * p.delta + fdamp;
    energy_n = 0.5 * kn * p.delta * p.delta;
    f_elastic = kn * p.delta;
  }
  out.f = out.fn * p.n;
  out.f_damp_n = (out.fn - f_elastic) * p.n;
  double energy_t = 0.0;
  if (FRICTION) {
    const Vec3 vt = tangential_velocity(p.dv, p.wa, p.wb, p.ra, p.rb, p.n);
    Vec3 xi = h.xi, xi_prev = h.xi;
    if (advance) {
      xi_prev = rotate_spring(xi, p.n);
      xi = xi_prev + dt * vt;
    }
    const Vec3 xi_trial = xi;
    const double kt = c.ktr * kn;
    const double gt = sticking_dashpot(gn * c.sqrt_ktr, h.sliding, advance);    // dashpot(zeta, kt, meff)
    const Vec3 ft = coulomb_friction(xi, vt, kt, gt, c.mu, out.fn, out.sliding);
    out.f = out.f + ft;
    const Vec3 nxft = cross(p.n, ft);
    out.torque_a = -p.ra * nxft;
    out.torque_b = -p.rb * nxft;
    energy_t = spring_energy(kt, xi);
    // f_t = -k_t xi - gamma_t v_t when sticking; sliding, the reset spring carries it alone
    out.f_damp_t = out.sliding ? Vec3{} : -gt * vt;
    const Vec3 nxfd = cross(p.n, out.f_damp_t);
    out.tq_damp_a = -p.ra * nxfd;
    out.tq_damp_b = -p.rb * nxfd;
    if (advance) {
      if (out.sliding) out.slip_work = slip_increment_work(kt, xi_prev, xi, xi_trial);
      out.spring_before = spring_energy(kt, h.xi);
      out.spring_after = energy_t;
      h.xi = xi;
      h.sliding = out.sliding;
    }
  }
  if (ROLLING) {
    const Vec3 mr = rolling_torque(p.wa - p.wb, c.mu_roll, effective_radius(p.ra, p.rb), out.fn);
    out.torque_a = out.torque_a + mr;
    out.torque_b = out.torque_b - mr;
    out.tq_damp_a = out.tq_damp_a + mr;
    out.tq_damp_b = out.tq_damp_b - mr;
  }
  out.energy = energy_n + energy_t;
  return out;
}

}    // namespace icedem

#endif
