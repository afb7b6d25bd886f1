// IceDEM core: floe-scale contact laws (pair_style ice/floe), engine-free.
// Floes are plan-view discs of radius r and thickness h (Damsgaard et al. 2018, Granular.jl;
// Damsgaard, Sergienko & Adcroft 2021, floe-scale ridging).
#ifndef ICEDEM_CORE_FLOE_H
#define ICEDEM_CORE_FLOE_H

#include "core/contact.h"

#include <algorithm>
#include <cmath>

namespace icedem {

// k_n = E A / L with A = h_min R_min, L = R_min: k_n = E h_min (Damsgaard et al. 2018, eq. 11)
inline double floe_normal_stiffness(double E, double h1, double h2) { return E * std::min(h1, h2); }

// F_c = K_Ic min(h1, h2)^n: compressive failure force of a floe contact, n = 3/2 by default
// (Damsgaard, Sergienko & Adcroft 2021, eq. 1: ||f_n + f_t|| <= K_Ic min(h_i, h_j)^(3/2))
inline double floe_failure_force(double K_Ic, double h1, double h2, double n = 1.5)
{
  const double h = std::min(h1, h2);
  return n == 1.5 ? K_Ic * h * std::sqrt(h) : K_Ic * std::pow(h, n);
}

// Share of a failed contact's ridged area taken by floe a: the thinner floe (the one that fails,
// h_min in F_c) supplies the ridged ice; floes of equal thickness share it equally.
inline double ridge_share_a(double ha, double hb) { return ha < hb ? 1.0 : ha > hb ? 0.0 : 0.5; }

// A = r1^2 acos(x1/r1) - x1 sqrt(r1^2 - x1^2) + (same for 2), x1 = (d^2 + r1^2 - r2^2)/(2d),
// x2 = d - x1: area of the lens where two discs of radii r1, r2 at distance d overlap
inline double disc_overlap_area(double r1, double r2, double d)
{
  if (d >= r1 + r2) return 0.0;
  const double rmin = std::min(r1, r2);
  if (d <= std::fabs(r1 - r2)) return kPi * rmin * rmin;
  const double x1 = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
  const double x2 = d - x1;
  const double c1 = std::max(-1.0, std::min(1.0, x1 / r1));
  const double c2 = std::max(-1.0, std::min(1.0, x2 / r2));
  const double a = std::sqrt(std::max(0.0, r1 * r1 - x1 * x1));
  return r1 * r1 * std::acos(c1) + r2 * r2 * std::acos(c2) - d * a;
}

// sigma_n = rho_i g h_min (1 - rho_i/rho_w): normal stress on the post-failure slip surface,
// the weight of the freeboard part of the thinner floe that overrides the other (hydrostatic)
inline double floe_slip_stress(double rho_w, double rho_i, double g, double h1, double h2)
{
  return rho_i * g * std::min(h1, h2) * (1.0 - rho_i / rho_w);
}

// Volume-conserving ridging: a floe that loses plan area dA (its share of the overlap growth of
// its failed contacts, ridge_share_a) shrinks to r'^2 = r^2 - dA/pi and thickens to h' = h r^2/r'^2, so pi r^2 h
// is unchanged. Returns false (and changes nothing) when the area would vanish.
inline bool ridge_floe(double dA, double &r, double &h)
{
  const double r2 = r * r;
  const double r2new = r2 - dA / kPi;
  if (!(r2new > 0.0)) return false;
  h = h * (r2 / r2new);
  r = std::sqrt(r2new);
  return true;
}

// phi = min(1, t/tau): healed fraction of a failed contact after time t in contact (tau > 0)
inline double heal_fraction(double t, double tau) { return tau > 0.0 ? std::min(1.0, t / tau) : 0.0; }

// F_cap = (1 - phi) sigma_n A + phi F_c: normal-force cap of a failed contact healing back
// towards the intact strength (phi = 0: pure slip surface; phi = 1: intact again)
inline double floe_post_failure_cap(double phi, double f_slip, double f_fail)
{
  return (1.0 - phi) * f_slip + phi * f_fail;
}

}    // namespace icedem

#endif
