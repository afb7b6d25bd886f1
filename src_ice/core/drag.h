// IceDEM core: projected areas of a partly submerged particle seen along a flow, and the
// linearly implicit quadratic-drag update (spheres/discs and columns). Pure functions, no LAMMPS types.
// h is the immersion depth (0 <= h <= 2r, icedem::submerged_depth); the emerged part of a
// sphere or disc is the same shape with depth 2r - h, so the air side reuses these functions.
#ifndef ICEDEM_CORE_DRAG_H
#define ICEDEM_CORE_DRAG_H

#include "core/buoyancy.h"

#include <algorithm>
#include <cmath>

namespace icedem {

// 3D, flow parallel to the surface: the silhouette is the disc of radius r cut at the water line, A = segment_area(r, h) (exact).
inline double cap_area_horizontal(double r, double h)
{
  return segment_area(r, h);
}

// 3D, flow along the vertical: A = pi (2rh - h^2) while h <= r (water-line disc), pi r^2 beyond (exact).
inline double cap_area_vertical(double r, double h)
{
  h = std::clamp(h, 0.0, 2.0 * r);
  return h <= r ? kPi * h * (2.0 * r - h) : kPi * r * r;
}

// 3D, flow along a unit direction with horizontal part sh and vertical part cv (sh^2 + cv^2 = 1): the
// shadow of the cap {|x| <= r} n {z <= -t}, t = r - h, is the disc part beyond the tangent line plus the
// projected water-line ellipse (semi-axes a, a|cv|, a^2 = r^2 - t^2), so (exact; derivation in docs/fix_ice_drag.md)
// A = segment_area(r, r - t/sh) + |cv| segment_area(a, a + t |cv|/sh).
inline double cap_projected_area(double r, double h, double sh, double cv)
{
  h = std::clamp(h, 0.0, 2.0 * r);
  sh = std::fabs(sh);
  cv = std::fabs(cv);
  const double n = std::sqrt(sh * sh + cv * cv);
  if (n == 0.0) return segment_area(r, h);
  sh /= n;
  cv /= n;
  const double t = r - h;
  const double a = std::sqrt(h * (2.0 * r - h));
  double h_disc, h_ellipse;
  if (sh > 0.0) {
    h_disc = r - t / sh;
    h_ellipse = a + t * cv / sh;
  } else {
    h_disc = t > 0.0 ? 0.0 : (t < 0.0 ? 2.0 * r : r);
    h_ellipse = t > 0.0 ? 2.0 * a : (t < 0.0 ? 0.0 : a);
  }
  const double ellipse = (a > 0.0 && cv > 0.0) ? cv * segment_area(a, h_ellipse) : 0.0;
  return segment_area(r, h_disc) + ellipse;
}

// Support function of the disc segment {|x| <= r} n {y <= -t}, t = r - h, in the unit direction (px, py) (convex geometry).
inline double segment_support(double r, double h, double px, double py)
{
  h = std::clamp(h, 0.0, 2.0 * r);
  const double t = r - h;
  if (r * py <= -t) return r;
  return std::sqrt(h * (2.0 * r - h)) * std::fabs(px) - t * py;
}

// 2D: submerged chord seen along the flow (ch, cv) = unit direction (horizontal, vertical):
// the width of the segment across the flow, w = s(p) + s(-p) with p = (-cv, ch) (exact); times unit depth.
inline double segment_projected_width(double r, double h, double ch, double cv)
{
  if (h <= 0.0) return 0.0;
  const double n = std::sqrt(ch * ch + cv * cv);
  if (n == 0.0) return std::clamp(h, 0.0, 2.0 * r);
  const double px = -cv / n, py = ch / n;
  return segment_support(r, h, px, py) + segment_support(r, h, -px, -py);
}

// Projected submerged area seen along a unit direction with horizontal part ch and vertical part cv.
inline double projected_area(int dimension, double r, double h, double ch, double cv)
{
  return dimension == 3 ? cap_projected_area(r, h, ch, cv) : segment_projected_width(r, h, ch, cv);
}

// Column seen along (ch, cv): A_p = (|ch| s d + |cv| A)/|(ch, cv)|, s = sqrt(A) in 3D (box face-on: exact), 1 in 2D (rectangle: exact).
inline double column_projected_area(int dimension, double footprint, double height, double d, double ch, double cv)
{
  d = std::clamp(d, 0.0, height);
  if (d <= 0.0) return 0.0;
  ch = std::fabs(ch);
  cv = std::fabs(cv);
  const double n = std::sqrt(ch * ch + cv * cv);
  const double side = dimension == 3 ? std::sqrt(footprint) : 1.0;
  if (n == 0.0) return side * d;
  return (ch * side * d + cv * footprint) / n;
}

// Lever arm of a column's rotational drag: half its horizontal size, sqrt(A)/2 in 3D, w/2 in 2D.
inline double column_lever_arm(int dimension, double footprint)
{
  return 0.5 * (dimension == 3 ? std::sqrt(footprint) : footprint);
}

// Quadratic-drag coefficient c = 0.5 rho Cd A, so that F = c |du| du (Morison form drag).
inline double quadratic_coefficient(double rho, double cd, double area)
{
  return 0.5 * rho * cd * area;
}

// Linearly implicit drag, one velocity component over one kick dt (IceDEM scheme, docs/fix_ice_drag.md):
// m (v1 - v0)/dt = fo + S - G v1 with G = sum c_k |du_k(v0)|, S = sum G_k u_k; returns the drag S - G v1.
// With fo = 0 and one term, v1 = u - (u - v0)/(1 + c|du0| dt/m), the exact solution of m dv/dt = c|du|du.
inline double implicit_drag(double v0, double fo, double gsum, double ssum, double dt_over_m)
{
  const double v1 = (v0 + dt_over_m * (fo + ssum)) / (1.0 + dt_over_m * gsum);
  return ssum - gsum * v1;
}

// gamma = rho_w C_h S_wet |du_h|: skin-drag rate of the ice-ocean stress tau = rho_w C_h |du| du
// on the wetted surface, parallel to the water surface (du_h: the horizontal relative velocity)
inline double skin_drag_rate(double rho, double ch, double wetted, double du_h)
{
  return rho * ch * wetted * du_h;
}

// gamma = 0.5 rho_w C_r S_wet L^3 |omega|: rate of the rotational drag torque T = -gamma omega, a
// quadratic drag 0.5 rho_w C_r (omega L)^2 on the wetted surface at lever arm L
inline double rotational_drag_rate(double rho, double cr, double wetted, double lever, double omega_abs)
{
  return 0.5 * rho * cr * wetted * lever * lever * lever * omega_abs;
}

}    // namespace icedem

#endif
