// IceDEM core: contact laws between ice blocks (pair_style ice/contact), engine-free.
// Linear spring-dashpot normal force with a plastic (crushing) pressure limit after Hopkins,
// and Coulomb friction with a Cundall-Strack tangential history spring.
// Sign conventions: n is the unit normal from particle 2 to particle 1, delta > 0 the
// overlap, v_rel the velocity of 1's contact point relative to 2's. Forces act on 1.
#ifndef ICEDEM_CORE_CONTACT_H
#define ICEDEM_CORE_CONTACT_H

#include "core/constants.h"
#include "core/vec3.h"

#include <algorithm>
#include <cmath>

namespace icedem {


// R* = r1 r2 / (r1 + r2): effective radius of two touching spheres (Johnson 1985, eq. 4.7)
inline double effective_radius(double r1, double r2) { return r1 * r2 / (r1 + r2); }

// 1 + 1/k = 3.5: omega^2 of the tangential mode over k_t/m* for solid spheres (I = k m r^2, the
// sphere's k = 2/5 is the smallest the integrators use): 1/m + r^2/I = (1 + 1/k)/m per sphere
static constexpr double kTangentialModeFactor = 1.0 + 1.0 / kSphereInertia;

// m* = m1 m2 / (m1 + m2): reduced mass of the two-body normal oscillator
inline double effective_mass(double m1, double m2) { return m1 * m2 / (m1 + m2); }

// k_n = E R*: linear normal stiffness of ice/contact, E times the effective contact length R*
inline double block_normal_stiffness(double E, double r1, double r2) { return E * effective_radius(r1, r2); }

// k_t / k_n = 2(1 - nu) / (2 - nu): Mindlin (1949) no-slip ratio, as used by Obermayr et al. (2011)
inline double tangential_stiffness_ratio(double nu) { return 2.0 * (1.0 - nu) / (2.0 - nu); }

// gamma = 2 zeta sqrt(k m*): dashpot coefficient of a linear oscillator with damping ratio zeta
inline double dashpot(double zeta, double k, double m) { return 2.0 * zeta * std::sqrt(k * m); }

// the same a^2 from d^2 and 1/d (no division, for the inner loop)
inline double contact_radius_sq_inv(double r1, double r2, double d2, double dinv)
{
  const double x = 0.5 * (d2 + r1 * r1 - r2 * r2) * dinv;
  return std::max(0.0, r1 * r1 - x * x);
}

// A = pi a^2: contact area of two overlapping spheres (3D), the intersection disc
inline double contact_area_3d(double a_sq) { return kPi * a_sq; }

// A = 2 a t: contact area of two overlapping discs of out-of-plane thickness t (2D)
inline double contact_area_2d(double a_sq, double t) { return 2.0 * std::sqrt(a_sq) * t; }

// Elastic-perfectly plastic normal law with offset (Hopkins-style crushing limit):
// f_e = k (delta - delta_p); on loading beyond f_cap = sigma_p A the offset grows,
// delta_p = delta - f_cap/k, so f_e = f_cap; unloading is elastic from delta_p; f_e >= 0.
// Returns f_e and updates delta_p; on_cap tells whether the limit was reached.
inline double plastic_normal(double k, double delta, double f_cap, double &delta_p, bool &on_cap)
{
  const double f_trial = k * (delta - delta_p);
  on_cap = f_trial > f_cap;
  if (on_cap) {
    delta_p = delta - f_cap / k;
    return f_cap;
  }
  return std::max(0.0, f_trial);
}

// The energy a plastic correction dissipates over one step: f_e dδ_p by the trapezoidal rule,
// (f_prev + f_now) ddelta_p / 2, where the elastic force moved from f_prev to f_now while the
// offset grew by ddelta_p. It is the work of the force over the step less the change of the
// elastic energy f_e^2/(2k), both trapezoidal as velocity Verlet's work is (docs/compute_ice_energy.md)
inline double plastic_increment_work(double f_prev, double f_now, double ddelta_p)
{
  return 0.5 * (f_prev + f_now) * ddelta_p;
}

// The same for a Coulomb slip of the tangential spring: it turned from xi_prev (already rotated
// into this step's tangent plane) to xi_now while xi_trial - xi_now of it slipped
inline double slip_increment_work(double kt, const Vec3 &xi_prev, const Vec3 &xi_now, const Vec3 &xi_trial)
{
  return 0.5 * kt * dot(xi_prev + xi_now, xi_trial - xi_now);
}

// The overlap at the last step: the centres moved apart by dt dv over the step (dv = v_a - v_b at
// the half step, x(n) - x(n-1) = dt v(n-1/2) in velocity Verlet), d = x_a - x_b now
inline double previous_overlap(double ra, double rb, const Vec3 &d, const Vec3 &dv, double dt)
{
  return ra + rb - norm(d - dt * dv);
}

// U = k_t |xi|^2 / 2: the energy of the tangential history spring
inline double spring_energy(double kt, const Vec3 &xi) { return 0.5 * kt * dot(xi, xi); }

// Total normal force: f = f_e + gamma * ddelta/dt, capped at f_cap (the force never exceeds
// sigma_p A) and zero once the elastic part has vanished (the surfaces have separated)
inline double capped_normal(double f_e, double f_damp, double f_cap)
{
  return f_e > 0.0 ? std::min(f_e + f_damp, f_cap) : 0.0;
}

// Cundall & Strack (1979) spring rotation: drop the component of the stored tangential
// displacement xi along the new normal n and restore its length, so it stays in the tangent plane
inline Vec3 rotate_spring(const Vec3 &xi, const Vec3 &n)
{
  const double len2 = dot(xi, xi);
  if (len2 == 0.0) return xi;
  const Vec3 p = xi - dot(xi, n) * n;
  const double p2 = dot(p, p);
  if (p2 == 0.0) return Vec3{};
  return std::sqrt(len2 / p2) * p;
}

// Tangential velocity of contact point 1 relative to 2 (n from 2 to 1, contact points at
// x1 - r1 n and x2 + r2 n): v_t = v_rel - (v_rel.n) n with v_rel = v1 - v2 - (r1 w1 + r2 w2) x n
inline Vec3 tangential_velocity(const Vec3 &dv, const Vec3 &w1, const Vec3 &w2, double r1, double r2,
                                const Vec3 &n)
{
  const Vec3 vr = dv - cross(r1 * w1 + r2 * w2, n);
  return vr - dot(vr, n) * n;
}

// The tangential dashpot a contact's friction sees: none when it is re-evaluated without moving
// its history on (the setup of a run, single()) after a step in which it slid, so that it applies
// that step's force again (the reset spring alone); gamma_t otherwise.
inline double sticking_dashpot(double gamma_t, bool slid, bool advance)
{
  return (!advance && slid) ? 0.0 : gamma_t;
}

// Coulomb friction with a history spring (Cundall & Strack 1979): trial force
// f_t = -k_t xi - gamma_t v_t; if |f_t| > mu |f_n| it is scaled back onto the Coulomb
// cone and the spring is reset to carry it alone, xi = -f_t/k_t (not -(f_t + gamma_t v_t)/k_t,
// with which a spring held against its dashpot stores energy no work paid for). Returns f_t.
inline Vec3 coulomb_friction(Vec3 &xi, const Vec3 &vt, double kt, double gamma_t, double mu, double fn,
                             bool &sliding)
{
  Vec3 ft = -kt * xi - gamma_t * vt;
  const double fmax = mu * std::fabs(fn);
  const double ft2 = dot(ft, ft);
  sliding = ft2 > fmax * fmax;
  if (sliding) {
    ft = (ft2 > 0.0 ? fmax / std::sqrt(ft2) : 0.0) * ft;
    // the spring alone holds the Coulomb force: k_t |xi| = mu |f_n|, so it stores at most
    // (mu f_n)^2/(2 k_t) and the dashpot does no work while sliding (docs/pair_ice_contact.md)
    xi = (kt > 0.0 ? -1.0 / kt : 0.0) * ft;
  }
  return ft;
}

// Constant-torque rolling resistance (Zhou et al. 1999, model A): M_r = -mu_r R* |f_n| w_rel/|w_rel|
// with w_rel = w1 - w2, acting on 1 (and -M_r on 2)
inline Vec3 rolling_torque(const Vec3 &w_rel, double mu_r, double r_eff, double fn)
{
  const double w = norm(w_rel);
  if (w == 0.0) return Vec3{};
  return (-mu_r * r_eff * std::fabs(fn) / w) * w_rel;
}

}    // namespace icedem

#endif
