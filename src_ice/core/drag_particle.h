// IceDEM core: the drag rates of one particle, composed from the drag laws of core/drag.h, as every
// engine's fix ice/drag applies them (docs/fix_ice_drag.md). Pure functions, no engine types.
#ifndef ICEDEM_CORE_DRAG_PARTICLE_H
#define ICEDEM_CORE_DRAG_PARTICLE_H

#include "core/buoyancy.h"
#include "core/constants.h"
#include "core/drag.h"

#include <algorithm>
#include <cmath>

namespace icedem {

// A particle as the drag sees it: its immersion depth h and vertical extent, and the areas the drag
// law exposes (a sphere or disc of radius r, or a column of height H and footprint A = m/(rho_i H)).
template <bool COLUMN> struct WettedParticle {
  int dimension;
  double r, height, footprint, h, extent;
  double area(double depth, double ch, double cv) const
  {
    return COLUMN ? column_projected_area(dimension, footprint, height, depth, ch, cv)
                  : projected_area(dimension, r, depth, ch, cv);
  }
  double surface() const
  {
    return COLUMN ? column_wetted_surface(dimension, footprint, height, h) : wetted_surface(dimension, r, h);
  }
};

// The particle of radius r and mass m centred at height centre under the water line level (columns:
// of height H and ice density rho_i).
template <bool COLUMN>
WettedParticle<COLUMN> wetted_particle(int dimension, double r, double m, double rho_i, double height,
                                       double centre, double level)
{
  WettedParticle<COLUMN> w{dimension, r, height, 0.0, 0.0, 0.0};
  w.extent = COLUMN ? height : 2.0 * r;
  w.footprint = COLUMN ? column_footprint(m, rho_i, height) : 0.0;
  w.h = COLUMN ? column_submerged_depth(height, centre, level) : submerged_depth(r, centre, level);
  return w;
}

// The linear drag rates of one particle, per component: g = sum of gamma, s = sum of gamma u_ref,
// for the implicit update implicit_drag(v, f, g, s, dt/m).
struct DragRates {
  double g[3] = {0.0, 0.0, 0.0}, s[3] = {0.0, 0.0, 0.0};
  void add(int k, double gamma, double uref)
  {
    g[k] += gamma;
    s[k] += gamma * uref;
  }
};

// Form drag gamma = 0.5 rho Cd A(direction) |du| (Morison), frozen at v_n-1/2, toward the reference
// velocity uref, over the ncomp in-plane components; axis is the vertical one.
template <bool COLUMN>
void add_form_drag(DragRates &rt, const WettedParticle<COLUMN> &w, const double *vi, int ncomp, int axis,
                   const double *uref, double rho, double coeff, double depth)
{
  double du[3] = {0.0, 0.0, 0.0}, n2 = 0.0;
  for (int k = 0; k < ncomp; k++) {
    du[k] = uref[k] - vi[k];
    n2 += du[k] * du[k];
  }
  if (n2 <= 0.0) return;
  const double n = std::sqrt(n2);
  const double cv = du[axis] / n;
  const double ch = std::sqrt(std::max(0.0, 1.0 - cv * cv));
  const double gamma = quadratic_coefficient(rho, coeff, w.area(depth, ch, cv)) * n;
  for (int k = 0; k < ncomp; k++) rt.add(k, gamma, uref[k]);
}

// Skin drag tau = rho_w Ch |du_h| du_h on the wetted surface, parallel to the water surface.
template <bool COLUMN>
void add_skin_drag(DragRates &rt, const WettedParticle<COLUMN> &w, const double *vi, int ncomp, int axis,
                   const double *u, double rho, double ch)
{
  double n2 = 0.0;
  for (int k = 0; k < ncomp; k++)
    if (k != axis) n2 += (u[k] - vi[k]) * (u[k] - vi[k]);
  const double gamma = skin_drag_rate(rho, ch, w.surface(), std::sqrt(n2));
  for (int k = 0; k < ncomp; k++)
    if (k != axis) rt.add(k, gamma, u[k]);
}

// Rotational drag T = -0.5 rho_w Cr S_wet L^3 |omega| omega, lever arm L = r (sphere) or half the
// column's width, implicit with the integrator's inertia 2/5 m r^2 over dt_ftm2v (the kick times the
// engine's ftm2v): adds it to tq and returns it in tdrag (components 0-2 in 3D, 2 in 2D).
template <bool COLUMN>
void add_rotational_drag(const WettedParticle<COLUMN> &w, double rho, double cr, double m, double dt_ftm2v,
                         const double *wi, double *tq, double *tdrag)
{
  const int k0 = w.dimension == 3 ? 0 : 2;
  double w2 = 0.0;
  for (int k = k0; k < 3; k++) w2 += wi[k] * wi[k];
  const double lever = COLUMN ? column_lever_arm(w.dimension, w.footprint) : w.r;
  const double gamma = rotational_drag_rate(rho, cr, w.surface(), lever, std::sqrt(w2));
  const double dt_over_i = dt_ftm2v / (kSphereInertia * m * w.r * w.r);
  if (gamma > 0.0)
    for (int k = k0; k < 3; k++) {
      const double td = implicit_drag(wi[k], tq[k], gamma, 0.0, dt_over_i);
      tq[k] += td;
      tdrag[k] = td;
    }
}

}    // namespace icedem

#endif
