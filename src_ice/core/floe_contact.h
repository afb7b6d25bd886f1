// IceDEM core: the whole floe contact law of pair_style ice/floe (intact -> failed -> slip
// surface -> healed), composed from the laws of core/floe.h and core/contact.h, engine-free.
// Plan view: floes are discs in the xy plane; seen from floe a (the lower atom ID), n from b to a.
#ifndef ICEDEM_CORE_FLOE_CONTACT_H
#define ICEDEM_CORE_FLOE_CONTACT_H

#include "core/floe.h"

#include <cfloat>

namespace icedem {

// per type pair: E, k_t/k_n, Coulomb mu, compressive failure coefficient K_Ic (0: never fails),
// damping ratio; and the hydrostatics of the slip surface and the healing time (0: none);
// the failure law F_c = K_Ic width h_min^fail_exp (width 1: K_Ic is a whole-contact coefficient);
// soften: a failed contact becomes the weak slip surface (false: it stays plastic at F_c)
struct FloeCoeff {
  double E = 0.0, ktr = 0.0, mu = 0.0, K_Ic = 0.0, zeta = 0.0;
  double rho_w = 0.0, rho_i = 0.0, g = 0.0, heal_tau = 0.0;
  double width = 1.0, fail_exp = 1.5;
  bool soften = true;
};

// one touching pair: unit normal (b to a), centre distance, radii, overlap, thicknesses,
// relative velocity v_a - v_b, spins about z, reduced mass
struct FloePair {
  Vec3 n;
  double r = 0.0, ra = 0.0, rb = 0.0, delta = 0.0, ha = 0.0, hb = 0.0;
  Vec3 dv;
  double wa = 0.0, wb = 0.0, meff = 0.0;
};

// the contact's history: tangential spring, plastic offset, failed flag, overlap area of the
// last step (ridging), time since failure (healing)
struct FloeHistory {
  Vec3 xi;
  double delta_p = 0.0;
  bool failed = false;
  double area = 0.0, tfail = 0.0;
  bool sliding = false;    // the contact slid at its last step (its spring alone carried f_t)
};

struct FloeForces {
  Vec3 f;                       // force on a (-f on b)
  double tz_a = 0.0, tz_b = 0.0;    // torques about z on a and on b
  double fn = 0.0, energy = 0.0;
  double ridge_a = 0.0, ridge_b = 0.0;    // plan area a and b ridge this step (their shares of
                                          // the failed contact's overlap growth)
  bool failed = false, sliding = false;    // the state after this evaluation
  // the dissipative parts, as for the block contact (core/block_contact.h): the force on a of the
  // normal and the tangential dashpot, the latter's torques about z on a and b; with advance, the
  // energy the slip surface's cap (at failure: down from the intact contact) and the Coulomb
  // corrections removed, and the tangential spring's energy before and after the step
  Vec3 f_damp_n, f_damp_t;
  double tz_damp_a = 0.0, tz_damp_b = 0.0;
  double slip_surface_work = 0.0, slip_work = 0.0, spring_before = 0.0, spring_after = 0.0;
};

// The floe contact (Damsgaard, Sergienko & Adcroft 2021): elastic, k_n = E h_min, with Coulomb
// friction, until ||f_n + f_t|| >= F_c = K_Ic width h_min^n; from then on a slip surface whose
// normal force is capped at sigma_n A_overlap (sigma_n the hydrostatic stress of the thinner
// floe), healing back towards the intact strength over heal_tau; without softening the cap
// stays F_c (perfectly plastic at the failure force). The thinner floe ridges the overlap growth. With advance the history moves on by
// dt; without it is only read (the setup of a run, single()).
template <bool FRICTION, bool RIDGE, bool HEAL>
inline FloeForces floe_contact(const FloeCoeff &c, const FloePair &p, FloeHistory &h, double dt,
                               bool advance)
{
  FloeForces out;
  const double vn = dot(p.dv, p.n);
  const double kn = floe_normal_stiffness(c.E, p.ha, p.hb);
  const double fdamp = -dashpot(c.zeta, kn, p.meff) * vn;
  bool failed = h.failed;
  const bool failed_before = h.failed;
  double delta_p = h.delta_p, area_prev = h.area, tfail = h.tfail;
  const double ffail = c.K_Ic > 0.0 ? floe_failure_force(c.K_Ic * c.width, p.ha, p.hb, c.fail_exp) : DBL_MAX;

  Vec3 xi, vt, xi_prev, xi_trial;
  double kt = 0.0, gt = 0.0;
  if (FRICTION) {
    vt = tangential_velocity(p.dv, Vec3{0.0, 0.0, p.wa}, Vec3{0.0, 0.0, p.wb}, p.ra, p.rb, p.n);
    xi = h.xi;
    xi_prev = h.xi;
    if (advance) {
      xi_prev = rotate_spring(xi, p.n);
      xi = xi_prev + dt * vt;
    }
    xi_trial = xi;
    kt = c.ktr * kn;
    gt = sticking_dashpot(dashpot(c.zeta, kt, p.meff), h.sliding, advance);
  }

  double fn = 0.0, fe = 0.0, area = 0.0;
  Vec3 ft;
  if (!failed) {
    fe = std::max(0.0, kn * (p.delta - delta_p));
    fn = fe + fdamp;
    if (FRICTION) {
      Vec3 xi_trial = xi;
      bool sliding = false;
      const Vec3 ft_trial = coulomb_friction(xi_trial, vt, kt, gt, c.mu, fn, sliding);
      const Vec3 ftot = fn * p.n + ft_trial;
      if (dot(ftot, ftot) >= ffail * ffail) {
        failed = true;
      } else {
        xi = xi_trial;
        ft = ft_trial;
        out.sliding = sliding;
      }
    } else if (std::fabs(fn) >= ffail) {
      failed = true;
    }
    if (failed) {    // compressive failure: from this step on the contact is a slip surface
      area = disc_overlap_area(p.ra, p.rb, p.r);
      area_prev = area;
      tfail = 0.0;
    }
  }
  if (failed) {
    if (!RIDGE || area == 0.0) area = disc_overlap_area(p.ra, p.rb, p.r);
    const double fslip = c.soften ? floe_slip_stress(c.rho_w, c.rho_i, c.g, p.ha, p.hb) * area : ffail;
    double fcap = fslip;
    double phi = 0.0;
    if (HEAL) {
      // from the step after failure the clock advances before it is read, so the history holds
      // the time this step read (a setup that re-reads the history repeats this step's cap)
      if (advance && failed_before) tfail += dt;
      phi = heal_fraction(tfail, c.heal_tau);
      fcap = floe_post_failure_cap(phi, fslip, ffail);
    }
    bool on_cap;
    const double delta_p_before = delta_p;
    fe = plastic_normal(kn, p.delta, fcap, delta_p, on_cap);
    fn = capped_normal(fe, fdamp, fcap);
    if (advance && delta_p > delta_p_before) {
      const double delta_prev = previous_overlap(p.ra, p.rb, p.r * p.n, p.dv, dt);
      const double fe_prev = std::max(0.0, kn * (delta_prev - delta_p_before));
      out.slip_surface_work = plastic_increment_work(fe_prev, fe, delta_p - delta_p_before);
    }
    if (FRICTION) ft = coulomb_friction(xi, vt, kt, gt, c.mu, fn, out.sliding);
    if (RIDGE) {
      const double grow = area - area_prev;
      if (advance && grow > 0.0) {
        const double share = ridge_share_a(p.ha, p.hb);
        out.ridge_a = share * grow;
        out.ridge_b = grow - out.ridge_a;
      }
      area_prev = area;
    }
    if (HEAL && advance && phi >= 1.0) failed = false;    // healed: intact again, elastic from the current offset
  }

  out.fn = fn;
  out.f = fn * p.n + ft;
  if (FRICTION) {
    const double nxft = p.n.x * ft.y - p.n.y * ft.x;
    out.tz_a = -p.ra * nxft;
    out.tz_b = -p.rb * nxft;
  }
  out.energy = 0.5 * fe * fe / kn + (FRICTION ? 0.5 * kt * dot(xi, xi) : 0.0);
  out.failed = failed;
  out.f_damp_n = (fn - fe) * p.n;
  if (FRICTION) {
    // f_t = -k_t xi - gamma_t v_t when sticking; sliding, the reset spring carries it alone
    out.f_damp_t = out.sliding ? Vec3{} : -gt * vt;
    const double nxfd = p.n.x * out.f_damp_t.y - p.n.y * out.f_damp_t.x;
    out.tz_damp_a = -p.ra * nxfd;
    out.tz_damp_b = -p.rb * nxfd;
    if (advance) {
      out.spring_before = spring_energy(kt, h.xi);
      out.spring_after = spring_energy(kt, xi);
      out.slip_work = slip_increment_work(kt, xi_prev, xi, xi_trial);
    }
  }
  if (advance) {
    if (FRICTION) {
      h.xi = xi;
      h.sliding = out.sliding;
    }
    h.delta_p = delta_p;
    h.failed = failed;
    h.area = area_prev;
    h.tfail = tfail;
  }
  return out;
}

}    // namespace icedem

#endif
